#include "benthic/mvs/fusion.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "benthic/core/error.h"
#include "lru_cache.h"

namespace benthic {
namespace {

struct Pixel {
  Eigen::Vector3d world;
  Eigen::Vector3d normal;  // world; zero when the map has none
  float depth = 0;
};

Pixel PixelPoint(const DenseView& view, const DepthMap& map, std::size_t k) {
  const int x = static_cast<int>(k % map.width), y = static_cast<int>(k / map.width);
  const Camera& c = view.camera;
  const float z = map.depth[k];
  const Eigen::Vector3d p((x + 0.5 - c.Cx()) / c.Fx() * z, (y + 0.5 - c.Cy()) / c.Fy() * z, z);
  const Rigid3d world_from_cam = view.cam_from_world.Inverse();
  Pixel pixel;
  pixel.world = world_from_cam * p;
  pixel.depth = z;
  pixel.normal = Eigen::Vector3d::Zero();
  if (map.HasNormals() && std::isfinite(map.normals[3 * k])) {
    pixel.normal = world_from_cam.rotation *
                   Eigen::Vector3d(map.normals[3 * k], map.normals[3 * k + 1], map.normals[3 * k + 2]);
  }
  return pixel;
}

// The pixel index of a world point in a view and the point's depth there; false when it falls
// outside the image or behind the camera.
bool ProjectInto(const DenseView& view, const Eigen::Vector3d& world, std::size_t& k, double& depth) {
  const Eigen::Vector3d p = view.cam_from_world * world;
  if (p.z() <= 0) return false;
  const Camera& c = view.camera;
  const double u = c.Fx() * p.x() / p.z() + c.Cx(), v = c.Fy() * p.y() / p.z() + c.Cy();
  if (!(u >= 0 && v >= 0 && u < c.width && v < c.height)) return false;
  k = static_cast<std::size_t>(std::floor(v)) * c.width + static_cast<std::size_t>(std::floor(u));
  depth = p.z();
  return true;
}

// A point being gathered.
struct Cluster {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d colour = Eigen::Vector3d::Zero();
  double scale = 0, confidence = 0;
  int pixels = 0;
  std::vector<std::uint32_t> images;

  void Add(const Pixel& p, const DenseView& view, const LoadedView& loaded, std::size_t k,
           const std::vector<std::uint32_t>& seen_by) {
    position += p.world;
    normal += p.normal;
    const float* rgb = &loaded.image.pixels[3 * k];
    colour += Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
    scale += p.depth * 2.0 / (view.camera.Fx() + view.camera.Fy());
    confidence += loaded.map.HasConfidence() && std::isfinite(loaded.map.confidence[k])
                      ? loaded.map.confidence[k] : 1.0;
    ++pixels;
    images.insert(images.end(), seen_by.begin(), seen_by.end());
  }
};

void Emit(Cluster& c, PointCloud& cloud) {
  std::sort(c.images.begin(), c.images.end());
  c.images.erase(std::unique(c.images.begin(), c.images.end()), c.images.end());
  const double n = c.pixels;
  cloud.positions.push_back(c.position / n);
  const Eigen::Vector3d normal = c.normal.norm() > 0 ? c.normal.normalized() : Eigen::Vector3d::Zero();
  cloud.normals.push_back(normal.cast<float>());
  cloud.colours.push_back((c.colour / n).cast<float>());
  cloud.scales.push_back(static_cast<float>(c.scale / n));
  cloud.confidences.push_back(static_cast<float>(c.confidence / n));
  cloud.AddViews(c.images);
}

}  // namespace

PointCloud FuseDepthMaps(const std::vector<DenseView>& views, const std::vector<FusionView>& order,
                         const ViewLoader& load, const FusionOptions& o, ProgressSink& sink,
                         FusionSummary* summary) {
  std::size_t most = 0;
  for (const FusionView& f : order) most = std::max(most, f.neighbours.size());
  LruCache<LoadedView> cache(load, o.cache_views > 0 ? o.cache_views : most + 1);
  std::map<int, const FusionView*> fusion_of;
  for (const FusionView& f : order) fusion_of[f.view] = &f;
  std::map<int, std::vector<bool>> taken;
  for (const FusionView& f : order) {
    const Camera& c = views.at(f.view).camera;
    taken[f.view].assign(static_cast<std::size_t>(c.width) * c.height, false);
  }
  const double cos_max = std::cos(o.max_normal_angle_deg * M_PI / 180.0);
  FusionSummary s;
  PointCloud cloud;
  Progress progress(sink, "mvs", "fuse depth maps", order.size());
  for (const FusionView& f : order) {
    const DenseView& view = views.at(f.view);
    // The neighbours' maps are held here for the whole view, whatever the cache drops.
    std::vector<std::pair<int, std::shared_ptr<const LoadedView>>> neighbours;
    for (const int j : f.neighbours) {
      if (fusion_of.count(j) > 0) neighbours.emplace_back(j, cache.Get(j));
    }
    const std::shared_ptr<const LoadedView> ref = cache.Get(f.view);
    std::vector<bool>& ref_taken = taken[f.view];
    for (std::size_t k = 0; k < ref->map.depth.size(); ++k) {
      if (!std::isfinite(ref->map.depth[k])) continue;
      ++s.pixels;
      if (ref_taken[k]) continue;
      ref_taken[k] = true;
      const Pixel seed = PixelPoint(view, ref->map, k);
      if (seed.normal.isZero()) {  // an isolated depth: no neighbour to orient it by
        ++s.dropped;
        continue;
      }
      Cluster cluster;
      cluster.Add(seed, view, *ref, k, f.images);
      for (const auto& [j, neighbour] : neighbours) {
        std::size_t q = 0;
        double projected = 0;
        if (!ProjectInto(views[j], seed.world, q, projected) || taken[j][q]) continue;
        const float dq = neighbour->map.depth[q];
        if (!std::isfinite(dq) || std::abs(dq - projected) > o.depth_tolerance * projected) continue;
        const Pixel p = PixelPoint(views[j], neighbour->map, q);
        if (seed.normal.dot(p.normal) < cos_max) continue;  // also refuses a missing normal
        taken[j][q] = true;
        cluster.Add(p, views[j], *neighbour, q, fusion_of.at(j)->images);
      }
      if (std::set<std::uint32_t>(cluster.images.begin(), cluster.images.end()).size() <
          static_cast<std::size_t>(o.min_views)) {
        ++s.dropped;
        continue;
      }
      Emit(cluster, cloud);
    }
    progress.Advance();
  }
  s.points = cloud.size();
  if (summary != nullptr) *summary = s;
  return cloud;
}

}  // namespace benthic
