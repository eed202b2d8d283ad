#include "benthic/matching/vocabulary.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "benthic/core/error.h"
#include "benthic/matching/descriptor_distance.h"

namespace benthic {

struct Vocabulary::Impl {
  std::vector<float> centres;  // words x 128
  int words = 0;
  std::unique_ptr<flann::Index<flann::L2<float>>> index;
};

namespace {

constexpr int kBranching = 16;

// Up to `budget` descriptors as floats, the same share from every image, strongest first.
std::vector<float> TrainingSample(const std::vector<const Descriptors*>& images, int budget,
                                  int per_image_limit) {
  const std::size_t per_image =
      images.empty() ? 0 : std::max<std::size_t>(1, budget / images.size());
  std::vector<float> sample;
  for (const Descriptors* d : images) {
    const std::size_t n = std::min<std::size_t>({per_image, static_cast<std::size_t>(d->rows),
                                                 static_cast<std::size_t>(per_image_limit)});
    for (std::size_t i = 0; i < n * kDescriptorLength; ++i) sample.push_back(d->data[i]);
  }
  return sample;
}

}  // namespace

Vocabulary::Vocabulary(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Vocabulary::Vocabulary(Vocabulary&&) noexcept = default;
Vocabulary::~Vocabulary() = default;

Vocabulary Vocabulary::Learn(const std::vector<const Descriptors*>& images,
                             const VocabularyOptions& o) {
  std::vector<float> sample = TrainingSample(images, o.training_descriptors, o.features_per_image);
  const int rows = static_cast<int>(sample.size() / kDescriptorLength);
  if (rows < 2 * kBranching) {
    throw BadInput("retrieval needs at least " + std::to_string(2 * kBranching) +
                   " features over all images to learn visual words; the project has " +
                   std::to_string(rows) + " (use --pairs exhaustive or sequential)");
  }
  const int wanted = std::max(kBranching, std::min(o.words, rows / 2));
  auto impl = std::make_unique<Impl>();
  impl->centres.resize(static_cast<std::size_t>(wanted) * kDescriptorLength);
  flann::Matrix<float> data(sample.data(), rows, kDescriptorLength);
  flann::Matrix<float> centres(impl->centres.data(), wanted, kDescriptorLength);
  flann::seed_random(o.seed);
  flann::KMeansIndexParams params(kBranching, 10, flann::FLANN_CENTERS_KMEANSPP);
  impl->words = flann::hierarchicalClustering<flann::L2<float>>(data, centres, params);
  Ensure(impl->words > 0, "vocabulary: hierarchical k-means found no clusters");
  impl->centres.resize(static_cast<std::size_t>(impl->words) * kDescriptorLength);
  impl->index = std::make_unique<flann::Index<flann::L2<float>>>(
      flann::Matrix<float>(impl->centres.data(), impl->words, kDescriptorLength),
      flann::KDTreeIndexParams(4));
  impl->index->buildIndex();
  return Vocabulary(std::move(impl));
}

int Vocabulary::Size() const { return impl_->words; }

std::vector<int> Vocabulary::Words(const Descriptors& d, int limit) const {
  const int n = std::min(d.rows, limit);
  if (n <= 0) return {};
  std::vector<float> queries(d.data.begin(), d.data.begin() + std::size_t(n) * kDescriptorLength);
  std::vector<std::size_t> nearest(n);
  std::vector<float> distances(n);
  flann::Matrix<std::size_t> nearest_m(nearest.data(), n, 1);
  flann::Matrix<float> distances_m(distances.data(), n, 1);
  flann::SearchParams params(32);
  params.cores = 1;
  impl_->index->knnSearch(flann::Matrix<float>(queries.data(), n, kDescriptorLength), nearest_m,
                          distances_m, 1, params);
  return std::vector<int>(nearest.begin(), nearest.end());
}

std::vector<std::vector<int>> RankBySimilarity(const std::vector<std::vector<int>>& frame_words,
                                               int vocabulary_size, int top_k) {
  const int n = static_cast<int>(frame_words.size());
  // Term counts per frame, and how many frames contain each word.
  std::vector<std::map<int, double>> counts(n);
  std::vector<int> frames_with(vocabulary_size, 0);
  for (int f = 0; f < n; ++f) {
    for (int w : frame_words[f]) counts[f][w] += 1;
    for (const auto& [w, c] : counts[f]) ++frames_with[w];
  }
  // Inverted file of L2-normalised TF-IDF weights.
  std::vector<std::vector<std::pair<int, double>>> postings(vocabulary_size);
  for (int f = 0; f < n; ++f) {
    const double terms = std::max<std::size_t>(1, frame_words[f].size());
    std::vector<std::pair<int, double>> weights;
    double norm2 = 0;
    for (const auto& [w, c] : counts[f]) {
      const double weight = (c / terms) * std::log(double(n) / frames_with[w]);
      weights.emplace_back(w, weight);
      norm2 += weight * weight;
    }
    const double scale = norm2 > 0 ? 1 / std::sqrt(norm2) : 0;
    for (const auto& [w, weight] : weights) {
      if (weight > 0) postings[w].emplace_back(f, weight * scale);
    }
  }
  std::vector<std::vector<std::pair<int, double>>> by_frame(n);
  for (int w = 0; w < vocabulary_size; ++w) {
    for (const auto& [f, weight] : postings[w]) by_frame[f].emplace_back(w, weight);
  }
  std::vector<std::vector<int>> ranking(n);
  std::vector<double> score(n);
  for (int f = 0; f < n; ++f) {
    std::fill(score.begin(), score.end(), 0.0);
    for (const auto& [w, weight] : by_frame[f]) {
      for (const auto& [g, other] : postings[w]) score[g] += weight * other;
    }
    std::vector<int> order;
    for (int g = 0; g < n; ++g) {
      if (g != f && score[g] > 0) order.push_back(g);
    }
    const std::size_t k = std::min<std::size_t>(order.size(), top_k);
    std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
      return score[a] != score[b] ? score[a] > score[b] : a < b;
    });
    order.resize(k);
    ranking[f] = std::move(order);
  }
  return ranking;
}

}  // namespace benthic
