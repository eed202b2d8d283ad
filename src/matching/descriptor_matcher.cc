#include "benthic/matching/descriptor_matcher.h"

#include <flann/flann.hpp>

#include <mutex>

#include "benthic/core/error.h"
#include "benthic/matching/descriptor_distance.h"

namespace benthic {
namespace {

// FLANN draws its random split dimensions from rand(): one index is built at a time, from its
// own seed, so that those at least do not depend on the thread interleaving.
std::mutex& FlannBuildMutex() {
  static std::mutex mutex;
  return mutex;
}

flann::Matrix<std::uint8_t> AsMatrix(const Descriptors& d) {
  return flann::Matrix<std::uint8_t>(const_cast<std::uint8_t*>(d.data.data()), d.rows,
                                     kDescriptorLength);
}

}  // namespace

struct DescriptorIndex::Flann {
  flann::Index<flann::L2<std::uint8_t>> index;
  explicit Flann(const flann::Matrix<std::uint8_t>& data, int trees)
      : index(data, flann::KDTreeIndexParams(trees)) {}
};

DescriptorIndex::DescriptorIndex(Descriptors descriptors, int trees, unsigned seed)
    : descriptors_(std::move(descriptors)) {
  Ensure(descriptors_.rows == 0 || descriptors_.cols == kDescriptorLength,
         "DescriptorIndex: descriptors are not 128-byte SIFT descriptors");
  if (descriptors_.rows < 2) return;
  std::lock_guard<std::mutex> lock(FlannBuildMutex());
  flann::seed_random(seed);
  flann_ = std::make_unique<Flann>(AsMatrix(descriptors_), trees);
  flann_->index.buildIndex();
}

DescriptorIndex::~DescriptorIndex() = default;

void DescriptorIndex::NearestTwo(const Descriptors& queries, int checks, std::vector<int>& indices,
                                 std::vector<float>& squared_distances) const {
  Ensure(flann_ != nullptr, "DescriptorIndex::NearestTwo: fewer than two descriptors");
  std::vector<std::size_t> found(static_cast<std::size_t>(queries.rows) * 2);
  squared_distances.assign(found.size(), 0);
  flann::Matrix<std::size_t> found_matrix(found.data(), queries.rows, 2);
  flann::Matrix<float> distance_matrix(squared_distances.data(), queries.rows, 2);
  flann::SearchParams params(checks);
  params.cores = 1;  // the caller runs pairs in parallel
  flann_->index.knnSearch(AsMatrix(queries), found_matrix, distance_matrix, 2, params);
  indices.assign(found.begin(), found.end());
}

FeatureMatches MatchDescriptors(const DescriptorIndex& a, const DescriptorIndex& b,
                                const DescriptorMatchOptions& o) {
  if (a.Size() < 2 || b.Size() < 2) return {};
  const double max_ssd = SsdFromUnitDistance(o.max_distance);
  const double ratio2 = o.ratio * o.ratio;
  // For each descriptor of `query`, its ratio-tested nearest in `index`, or -1.
  const auto one_way = [&](const DescriptorIndex& index, const DescriptorIndex& query) {
    std::vector<int> nearest;
    std::vector<float> ssd;
    index.NearestTwo(query.Data(), o.checks, nearest, ssd);
    std::vector<int> out(query.Size(), -1);
    for (int q = 0; q < query.Size(); ++q) {
      const float d1 = ssd[2 * q], d2 = ssd[2 * q + 1];
      if (d1 <= max_ssd && d1 < ratio2 * d2) out[q] = nearest[2 * q];
    }
    return out;
  };
  const std::vector<int> b_to_a = one_way(a, b);
  std::vector<int> a_to_b;
  if (o.cross_check) a_to_b = one_way(b, a);
  FeatureMatches matches;
  for (int j = 0; j < b.Size(); ++j) {
    const int i = b_to_a[j];
    if (i < 0) continue;
    if (o.cross_check && a_to_b[i] != j) continue;
    matches.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

}  // namespace benthic
