// The mesh seen from above, ray cast through geometry's RayCaster (report/rasters.h).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/core/error.h"
#include "benthic/geometry/ray_caster.h"
#include "benthic/report/rasters.h"

namespace benthic {
namespace {

constexpr std::uint8_t kBackground = 235;

// Depth colour: sand (nearest) to dark blue (furthest), t in [0, 1].
Eigen::Vector3f DepthColour(double t) {
  const Eigen::Vector3f near(0.93f, 0.85f, 0.62f), far(0.08f, 0.20f, 0.45f);
  return near + static_cast<float>(std::clamp(t, 0.0, 1.0)) * (far - near);
}

struct Scene {
  const TriangleMesh& mesh;
  const TopView& view;
  double depth_min = 0, depth_max = 0;
  Eigen::Vector3d light;

  Eigen::Vector3f Colour(const RayHit& hit) const {
    const Eigen::Vector3i& f = mesh.faces[hit.triangle];
    const Eigen::Vector3d a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area = n.norm();
    const double shade = area > 0 ? 0.35 + 0.65 * std::abs(n.dot(light)) / area : 1.0;
    Eigen::Vector3f colour;
    if (mesh.HasColour() && area > 0) {  // barycentric weights from sub-triangle areas
      const double wa = (b - hit.point).cross(c - hit.point).norm() / area;
      const double wb = (c - hit.point).cross(a - hit.point).norm() / area;
      const double wc = std::max(0.0, 1 - wa - wb);
      colour = static_cast<float>(wa) * mesh.colours[f[0]] + static_cast<float>(wb) * mesh.colours[f[1]] +
               static_cast<float>(wc) * mesh.colours[f[2]];
    } else {
      const double span = std::max(depth_max - depth_min, 1e-12);
      colour = DepthColour((view.Depth(hit.point) - depth_min) / span);
    }
    return (colour * static_cast<float>(shade)).cwiseMax(0.f).cwiseMin(1.f);
  }
};

}  // namespace

RgbRaster RenderMeshView(const TriangleMesh& mesh, const TopView& view, int long_side) {
  if (!mesh.IsMesh()) throw InternalError("RenderMeshView: the mesh has no faces");
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = -min;
  Scene scene{mesh, view, std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(),
              (-view.forward - 0.5 * view.right - 0.5 * view.down).normalized()};
  for (const Eigen::Vector3d& v : mesh.vertices) {
    min = min.cwiseMin(view.Screen(v));
    max = max.cwiseMax(view.Screen(v));
    scene.depth_min = std::min(scene.depth_min, view.Depth(v));
    scene.depth_max = std::max(scene.depth_max, view.Depth(v));
  }
  const ScreenFit fit = FitScreen(min, max, long_side, 8);
  const RayCaster caster(mesh);
  const double start = scene.depth_min - 1 - (scene.depth_max - scene.depth_min);
  RgbRaster raster{fit.width, fit.height, {}};
  raster.rgb.assign(3 * static_cast<std::size_t>(fit.width) * fit.height, kBackground);
  tbb::parallel_for(0, fit.height, [&](int y) {
    for (int x = 0; x < fit.width; ++x) {
      const Eigen::Vector2d s = fit.ScreenOf(Eigen::Vector2d(x + 0.5, y + 0.5));
      const std::optional<RayHit> hit = caster.Cast(view.Point(s, start), view.forward);
      if (!hit) continue;
      const Eigen::Vector3f c = scene.Colour(*hit);
      std::uint8_t* p = &raster.rgb[3 * (static_cast<std::size_t>(y) * fit.width + x)];
      for (int ch = 0; ch < 3; ++ch) p[ch] = static_cast<std::uint8_t>(std::lround(c[ch] * 255));
    }
  });
  return raster;
}

}  // namespace benthic
