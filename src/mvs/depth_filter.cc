#include "benthic/mvs/depth_filter.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace benthic {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

enum class Verdict { kKeep, kContradicted, kUnsupported };

Verdict Judge(const Eigen::Vector3d& world, const std::vector<NeighbourMap>& neighbours,
              const DepthFilterOptions& o) {
  // `inside`: the neighbours whose image the point falls in, whether or not their map has a
  // depth there. Only a point in none of them is unseen: one that a neighbour looks at but
  // found no depth for (a faint floor, a dark corner) is unsupported, not unseen.
  int support = 0, contradict = 0, inside = 0;
  for (const auto& [view, map] : neighbours) {
    const Eigen::Vector3d p = view->cam_from_world * world;
    if (p.z() <= 0) continue;
    const Camera& c = view->camera;
    const double u = c.Fx() * p.x() / p.z() + c.Cx(), v = c.Fy() * p.y() / p.z() + c.Cy();
    if (!(u >= 0 && v >= 0 && u < map->width && v < map->height)) continue;
    ++inside;
    const float d = map->depth[static_cast<std::size_t>(v) * map->width + static_cast<std::size_t>(u)];
    if (!std::isfinite(d)) continue;
    if (std::abs(d - p.z()) <= o.depth_tolerance * p.z()) {
      ++support;
    } else if (d > p.z() * (1 + o.depth_tolerance)) {
      ++contradict;
    }
  }
  if (contradict > support) return Verdict::kContradicted;
  if (support >= o.min_consistent || (inside == 0 && o.keep_unseen)) return Verdict::kKeep;
  return Verdict::kUnsupported;
}

void Drop(DepthMap& map, std::size_t k) {
  map.depth[k] = kNan;
  if (map.HasNormals()) map.normals[3 * k] = map.normals[3 * k + 1] = map.normals[3 * k + 2] = kNan;
  if (map.HasConfidence()) map.confidence[k] = kNan;
}

void Median(DepthMap& map, int radius) {
  const std::vector<float> in = map.depth;
  const int w = map.width, h = map.height;
  tbb::parallel_for(0, h, [&](int y) {
    std::vector<float> window;
    for (int x = 0; x < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      if (!std::isfinite(in[k])) continue;
      window.clear();
      for (int b = std::max(0, y - radius); b <= std::min(h - 1, y + radius); ++b) {
        for (int a = std::max(0, x - radius); a <= std::min(w - 1, x + radius); ++a) {
          const float d = in[static_cast<std::size_t>(b) * w + a];
          if (std::isfinite(d)) window.push_back(d);
        }
      }
      std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
      map.depth[k] = window[window.size() / 2];
    }
  });
}

}  // namespace

DepthFilterCounts FilterDepthMap(DepthMap& map, const DenseView& view,
                                 const std::vector<NeighbourMap>& neighbours,
                                 const DepthFilterOptions& o) {
  const Camera& c = view.camera;
  const Rigid3d world_from_cam = view.cam_from_world.Inverse();
  std::vector<Verdict> verdicts(map.depth.size(), Verdict::kKeep);
  DepthFilterCounts counts;
  tbb::parallel_for(0, map.height, [&](int y) {
    for (int x = 0; x < map.width; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * map.width + x;
      const float z = map.depth[k];
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p((x + 0.5 - c.Cx()) / c.Fx() * z, (y + 0.5 - c.Cy()) / c.Fy() * z, z);
      verdicts[k] = Judge(world_from_cam * p, neighbours, o);
    }
  });
  for (std::size_t k = 0; k < map.depth.size(); ++k) {
    if (!std::isfinite(map.depth[k])) continue;
    ++counts.before;
    if (o.max_depth > 0 && map.depth[k] > o.max_depth) {
      ++counts.too_deep;
    } else if (verdicts[k] == Verdict::kContradicted) {
      ++counts.contradicted;
    } else if (verdicts[k] == Verdict::kUnsupported) {
      ++counts.unsupported;
    } else {
      ++counts.after;
      continue;
    }
    Drop(map, k);
  }
  if (o.median_radius > 0) Median(map, o.median_radius);
  return counts;
}

}  // namespace benthic
