#pragma once
// Descriptor matching between two images through FLANN: randomised kd-trees over each image's
// descriptors (built once per image and reused for every pair), the two nearest neighbours of
// every descriptor of the other image, Lowe's ratio test, an absolute distance limit and,
// optionally, the cross check (a match must be the nearest in both directions).
#include <memory>

#include "benthic/core/database.h"

namespace benthic {

struct DescriptorMatchOptions {
  double ratio = 0.8;         // nearest / second-nearest distance must be below
  double max_distance = 0.7;  // distance limit (unit descriptors, 0..2)
  bool cross_check = true;    // keep only matches that are nearest both ways
  int checks = 64;            // FLANN leaves visited per query: more is slower and more exact
};

class DescriptorIndex {
 public:
  // `trees` randomised kd-trees; `seed` seeds FLANN's own random choices, but FLANN 1.9 also
  // shuffles each tree from std::random_device, so the trees (and the approximate matches)
  // can differ between runs.
  DescriptorIndex(Descriptors descriptors, int trees, unsigned seed);
  ~DescriptorIndex();
  DescriptorIndex(const DescriptorIndex&) = delete;
  DescriptorIndex& operator=(const DescriptorIndex&) = delete;

  const Descriptors& Data() const { return descriptors_; }
  int Size() const { return descriptors_.rows; }
  // For each row of `queries`: the nearest and second-nearest descriptors of this index and
  // their squared distances (stored-byte units). Needs Size() >= 2.
  void NearestTwo(const Descriptors& queries, int checks, std::vector<int>& indices,
                  std::vector<float>& squared_distances) const;

 private:
  struct Flann;
  Descriptors descriptors_;
  std::unique_ptr<Flann> flann_;
};

// Matches (index in a, index in b).
FeatureMatches MatchDescriptors(const DescriptorIndex& a, const DescriptorIndex& b,
                                const DescriptorMatchOptions& options);

}  // namespace benthic
