#pragma once
// FSSR's samples (fssr.h): the cloud's oriented points checked and placed in the octree's cube,
// each at the level whose node size is at most its scale and more than half of it, sorted by
// their node (level, then Morton order within the level), and the buckets that find the samples
// reaching a point.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "benthic/geometry/point_cloud.h"
#include "benthic/mesh/fssr.h"
#include "benthic/mesh/linear_octree.h"

namespace benthic {

// A sample reaches no farther than this many scales (the weight's support, a cylinder of
// radius 3 and half-height 3 scales, lies in a ball of radius 3 sqrt 2).
inline constexpr double kFssrReach = 4.242640687119285;

struct FssrSamples {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the octree's cube
  double size = 1;
  std::vector<Eigen::Vector3f> positions;  // relative to origin, metres
  std::vector<Eigen::Vector3f> normals;    // unit
  std::vector<float> scales;               // metres, times FssrOptions::scale_factor
  std::vector<float> confidences;          // 1 when the cloud has none
  std::vector<Eigen::Vector3f> colours;    // empty when the cloud has none
  std::vector<NodeKey> nodes;              // each sample's node, sorted
  // The samples at level l are [level_begin[l], level_begin[l + 1]).
  std::array<std::size_t, kMaxOctreeLevel + 2> level_begin{};
  std::array<float, kMaxOctreeLevel + 1> max_scale{};  // the largest scale at each level
  std::size_t skipped = 0;  // points without a usable normal, scale or confidence
  std::size_t clamped = 0;  // points finer than the deepest level, held there

  std::size_t Count() const { return positions.size(); }
  bool HasLevel(int level) const { return level_begin[level] < level_begin[level + 1]; }
};

// BadInput when the cloud is empty, has no normals or no scales (naming what is missing), or no
// point has a finite position, a non-zero normal, a positive scale and a non-negative confidence
// (the others are skipped and counted).
FssrSamples PrepareFssrSamples(const PointCloud& cloud, const FssrOptions& options);

// The samples of level l grouped by their ancestor kBucketLevels above (or the root): a group is
// a contiguous range since the samples are in Morton order.
class SampleBuckets {
 public:
  static constexpr int kBucketLevels = 3;
  static int BucketLevel(int level) { return level > kBucketLevels ? level - kBucketLevels : 0; }

  explicit SampleBuckets(const FssrSamples& samples);
  // The samples of `level` in the bucket at `cell` (of BucketLevel(level)); begin == end when none.
  void Find(int level, const Eigen::Vector3i& cell, std::size_t& begin, std::size_t& end) const;

 private:
  static std::uint64_t Key(int level, const Eigen::Vector3i& cell);
  std::vector<std::uint64_t> keys_;  // sorted, as the samples are
  SortedKeyIndex index_;
  std::vector<std::size_t> begin_;   // bucket k is [begin_[k], begin_[k + 1])
};

}  // namespace benthic
