#include "benthic/mvs/depth_normals.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "benthic/core/error.h"

namespace benthic {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
// A neighbour whose depth differs by more than this share is across an edge, not on the surface.
constexpr float kMaxRelativeStep = 0.05f;
constexpr int kMinPoints = 6;

}  // namespace

void ComputeNormals(const Camera& camera, DepthMap& map, int radius) {
  Ensure(camera.model == CameraModel::kPinhole, "ComputeNormals needs a PINHOLE camera");
  Ensure(radius >= 1, "ComputeNormals: the radius must be at least 1");
  const int w = map.width, h = map.height;
  const double fx = camera.Fx(), fy = camera.Fy(), cx = camera.Cx(), cy = camera.Cy();
  auto point = [&](int x, int y, double z) {
    return Eigen::Vector3d((x + 0.5 - cx) / fx * z, (y + 0.5 - cy) / fy * z, z);
  };
  map.normals.assign(3 * static_cast<std::size_t>(w) * h, kNan);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float z = map.depth[i];
      if (!std::isfinite(z)) continue;
      // The plane through the window's points on the same surface: the normal is the direction
      // of their least spread (the smallest eigenvector of their covariance).
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
      int n = 0;
      for (int b = std::max(0, y - radius); b <= std::min(h - 1, y + radius); ++b) {
        for (int a = std::max(0, x - radius); a <= std::min(w - 1, x + radius); ++a) {
          const float d = map.depth[static_cast<std::size_t>(b) * w + a];
          if (!std::isfinite(d) || std::abs(d - z) > kMaxRelativeStep * z) continue;
          const Eigen::Vector3d p = point(a, b, d);
          sum += p;
          outer += p * p.transpose();
          ++n;
        }
      }
      if (n < kMinPoints) continue;
      const Eigen::Vector3d mean = sum / n;
      const Eigen::Matrix3d covariance = outer / n - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
      solver.computeDirect(covariance);
      Eigen::Vector3d normal = solver.eigenvectors().col(0);
      // A line of points (one row or column) has no plane.
      if (!(solver.eigenvalues()(1) > 0) || !normal.allFinite()) continue;
      if (normal.dot(point(x, y, z)) > 0) normal = -normal;  // facing the camera
      for (int k = 0; k < 3; ++k) map.normals[3 * i + k] = static_cast<float>(normal[k]);
    }
  });
}

}  // namespace benthic
