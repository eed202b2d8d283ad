// The report's view from above and the fit of a picture (report/top_view.h).
#include "benthic/report/top_view.h"

#include <algorithm>
#include <cmath>

namespace benthic {

TopView TopViewOfCameras(const std::vector<Rigid3d>& cams_from_world) {
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  for (const Rigid3d& cam_from_world : cams_from_world) {
    const Eigen::Matrix3d world_from_cam = cam_from_world.rotation.conjugate().toRotationMatrix();
    forward += world_from_cam.col(2);
    right += world_from_cam.col(0);
  }
  if (forward.norm() < 1e-9) return {};
  forward.normalize();
  right -= right.dot(forward) * forward;
  if (right.norm() < 1e-9) return {};
  right.normalize();
  TopView view;
  view.forward = forward;
  view.right = right;
  view.down = forward.cross(right);
  return view;
}

ScreenFit FitScreen(const Eigen::Vector2d& min, const Eigen::Vector2d& max, int long_side,
                    double margin) {
  ScreenFit fit;
  fit.min = min;
  fit.margin = margin;
  const Eigen::Vector2d extent = max - min;
  const double longer = std::max(extent.x(), extent.y());
  fit.scale = longer > 0 ? (long_side - 2 * margin) / longer : 1;
  fit.width = static_cast<int>(std::ceil(2 * margin + extent.x() * fit.scale - 1e-9));
  fit.height = static_cast<int>(std::ceil(2 * margin + extent.y() * fit.scale - 1e-9));
  return fit;
}

}  // namespace benthic
