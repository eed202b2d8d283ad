#pragma once
// Image retrieval by bag of visual words, for choosing which frames to match.
//
// The vocabulary is learnt from the project's own descriptors: up to `training_descriptors`
// of them, taken evenly from every image, are clustered by FLANN's hierarchical k-means
// (flann::hierarchicalClustering) into about `words` visual words, the leaves of the tree. A
// descriptor's word is its nearest cluster centre (a FLANN kd-tree over the centres).
// Each frame becomes a TF-IDF vector over the words (term frequency times log(N / frames that
// contain the word)), L2-normalised; the similarity of two frames is the dot product, summed
// through an inverted file so that only frames sharing words are touched.
#include <memory>
#include <vector>

#include "benthic/core/database.h"

namespace benthic {

struct VocabularyOptions {
  int words = 4096;                   // about this many visual words
  int training_descriptors = 200000;  // descriptors clustered to learn them
  int features_per_image = 2000;      // the strongest features of each image that vote
  unsigned seed = 0;                  // k-means seeding and kd-trees
};

class Vocabulary {
 public:
  // Learns from `images` (descriptor tables; the strongest first, as benthic-features stores).
  static Vocabulary Learn(const std::vector<const Descriptors*>& images, const VocabularyOptions& o);
  Vocabulary(Vocabulary&&) noexcept;
  ~Vocabulary();

  int Size() const;
  // The word of each of the first `limit` descriptors.
  std::vector<int> Words(const Descriptors& descriptors, int limit) const;

 private:
  struct Impl;
  explicit Vocabulary(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// For every frame (its visual words), the others ranked by TF-IDF similarity, most similar
// first, at most `top_k` each.
std::vector<std::vector<int>> RankBySimilarity(const std::vector<std::vector<int>>& frame_words,
                                               int vocabulary_size, int top_k);

}  // namespace benthic
