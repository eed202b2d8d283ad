#include "fssr_samples.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "benthic/core/error.h"

namespace benthic {
namespace {

bool Usable(const PointCloud& cloud, std::size_t i) {
  const float n = cloud.normals[i].norm();
  const float s = cloud.scales[i];
  const bool confidence_ok = !cloud.HasConfidences() ||
                             (std::isfinite(cloud.confidences[i]) && cloud.confidences[i] > 0);
  return cloud.positions[i].allFinite() && std::isfinite(n) && n > 0 && std::isfinite(s) && s > 0 &&
         confidence_ok;
}

void CheckCloud(const PointCloud& cloud) {
  if (cloud.size() == 0) throw BadInput("FSSR: the point cloud is empty");
  if (!cloud.HasNormals()) {
    throw BadInput("FSSR: the point cloud has no normals (PLY properties nx, ny, nz); FSSR needs "
                   "oriented points, e.g. benthic-mvs's dense/fused.ply");
  }
  if (!cloud.HasScales()) {
    throw BadInput("FSSR: the point cloud has no per-point scale (PLY property 'scale', the "
                   "sample's footprint in metres); benthic-mvs's fusion writes it");
  }
  CheckPointCloud(cloud);
}

// Places the samples in a cube that holds every sample's reach, of a side that is the largest
// scale times a power of two: a sample of that scale gets a node of exactly its scale, as every
// sample does when all have one scale (the octree is as fine as the samples, no finer).
void ChooseCube(const std::vector<Eigen::Vector3d>& positions, double max_scale,
                FssrSamples& samples) {
  Eigen::Vector3d lo = positions[0], hi = positions[0];
  for (const Eigen::Vector3d& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double needed = (hi - lo).maxCoeff() + 2 * kFssrReach * max_scale;
  samples.size = max_scale * std::exp2(std::ceil(std::log2(needed / max_scale)));
  samples.origin = 0.5 * (lo + hi) - Eigen::Vector3d::Constant(0.5 * samples.size);
}

}  // namespace

FssrSamples PrepareFssrSamples(const PointCloud& cloud, const FssrOptions& options) {
  CheckCloud(cloud);
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (Usable(cloud, i)) kept.push_back(static_cast<std::uint32_t>(i));
  }
  FssrSamples samples;
  samples.skipped = cloud.size() - kept.size();
  if (kept.empty()) {
    throw BadInput("FSSR: no point of the cloud has a finite position, a non-zero normal, a "
                   "positive scale and a positive confidence");
  }
  std::vector<Eigen::Vector3d> positions(kept.size());
  double max_scale = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    positions[k] = cloud.positions[kept[k]];
    max_scale = std::max(max_scale, options.scale_factor * cloud.scales[kept[k]]);
  }
  ChooseCube(positions, max_scale, samples);
  // Each sample's node and its place in the sorted order.
  std::vector<std::pair<NodeKey, std::uint32_t>> order(kept.size());
  std::vector<char> clamped(kept.size(), 0);
  tbb::parallel_for(std::size_t{0}, kept.size(), [&](std::size_t k) {
    const double scale = options.scale_factor * cloud.scales[kept[k]];
    int level = static_cast<int>(std::ceil(std::log2(samples.size / scale)));
    if (level > kMaxOctreeLevel) clamped[k] = 1;
    level = std::clamp(level, 0, kMaxOctreeLevel);
    const double node = samples.size / (1 << level);
    const Eigen::Vector3d cell = ((positions[k] - samples.origin) / node).array().floor();
    const Eigen::Vector3i c = cell.cast<int>().cwiseMax(0).cwiseMin((1 << level) - 1);
    order[k] = {MakeNodeKey(level, c), static_cast<std::uint32_t>(k)};
  });
  tbb::parallel_sort(order.begin(), order.end());
  for (char c : clamped) samples.clamped += c;
  const std::size_t n = kept.size();
  samples.positions.resize(n);
  samples.normals.resize(n);
  samples.scales.resize(n);
  samples.confidences.resize(n);
  samples.nodes.resize(n);
  if (cloud.HasColours()) samples.colours.resize(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t j) {
    const std::uint32_t k = order[j].second, i = kept[k];
    samples.nodes[j] = order[j].first;
    samples.positions[j] = (positions[k] - samples.origin).cast<float>();
    samples.normals[j] = cloud.normals[i].normalized();
    samples.scales[j] = static_cast<float>(options.scale_factor * cloud.scales[i]);
    samples.confidences[j] = cloud.HasConfidences() ? cloud.confidences[i] : 1.0f;
    if (cloud.HasColours()) samples.colours[j] = cloud.colours[i];
  });
  std::size_t j = 0;
  for (int level = 0; level <= kMaxOctreeLevel; ++level) {
    samples.level_begin[level] = j;
    for (; j < n && NodeLevel(samples.nodes[j]) == level; ++j) {
      samples.max_scale[level] = std::max(samples.max_scale[level], samples.scales[j]);
    }
  }
  samples.level_begin[kMaxOctreeLevel + 1] = n;
  return samples;
}

std::uint64_t SampleBuckets::Key(int level, const Eigen::Vector3i& cell) {
  return (std::uint64_t(level) << 58) | MakeNodeKey(BucketLevel(level), cell);
}

SampleBuckets::SampleBuckets(const FssrSamples& samples) {
  std::vector<std::uint64_t>& keys = keys_;
  for (std::size_t i = 0; i < samples.nodes.size(); ++i) {
    const int level = NodeLevel(samples.nodes[i]);
    const Eigen::Vector3i cell = NodeCell(samples.nodes[i]).array() / (1 << (level - BucketLevel(level)));
    const std::uint64_t key = Key(level, cell);
    if (keys.empty() || keys.back() != key) {
      keys.push_back(key);
      begin_.push_back(i);
    }
  }
  begin_.push_back(samples.nodes.size());
  index_ = SortedKeyIndex(keys, 12);
}

void SampleBuckets::Find(int level, const Eigen::Vector3i& cell, std::size_t& begin,
                         std::size_t& end) const {
  const std::uint32_t k = index_.Find(keys_, Key(level, cell));
  if (k == SortedKeyIndex::kAbsent) {
    begin = end = 0;
    return;
  }
  begin = begin_[k];
  end = begin_[k + 1];
}

}  // namespace benthic
