#include "benthic/mvs/depth_normals.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "benthic/core/error.h"

namespace benthic {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
// A neighbour whose depth differs by more than this share is across an edge, not on the surface.
constexpr float kMaxRelativeStep = 0.05f;

}  // namespace

void ComputeNormals(const Camera& camera, DepthMap& map) {
  Ensure(camera.model == CameraModel::kPinhole, "ComputeNormals needs a PINHOLE camera");
  const int w = map.width, h = map.height;
  const double fx = camera.Fx(), fy = camera.Fy(), cx = camera.Cx(), cy = camera.Cy();
  auto point = [&](int x, int y) {
    const double z = map.depth[static_cast<std::size_t>(y) * w + x];
    return Eigen::Vector3d((x + 0.5 - cx) / fx * z, (y + 0.5 - cy) / fy * z, z);
  };
  auto usable = [&](int x, int y, float z) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const float d = map.depth[static_cast<std::size_t>(y) * w + x];
    return std::isfinite(d) && std::abs(d - z) <= kMaxRelativeStep * z;
  };
  // The difference along one axis: central, or one-sided at an edge; false when neither exists.
  auto difference = [&](int x, int y, int dx, int dy, float z, Eigen::Vector3d& out) {
    const bool ahead = usable(x + dx, y + dy, z), behind = usable(x - dx, y - dy, z);
    if (!ahead && !behind) return false;
    out = (ahead ? point(x + dx, y + dy) : point(x, y)) - (behind ? point(x - dx, y - dy) : point(x, y));
    return true;
  };
  map.normals.assign(3 * static_cast<std::size_t>(w) * h, kNan);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float z = map.depth[i];
      Eigen::Vector3d du, dv;
      if (!std::isfinite(z) || !difference(x, y, 1, 0, z, du) || !difference(x, y, 0, 1, z, dv)) continue;
      Eigen::Vector3d n = du.cross(dv);
      if (n.norm() == 0) continue;
      n.normalize();
      if (n.dot(point(x, y)) > 0) n = -n;  // facing the camera
      for (int k = 0; k < 3; ++k) map.normals[3 * i + k] = static_cast<float>(n[k]);
    }
  }
}

}  // namespace benthic
