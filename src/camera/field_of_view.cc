#include "benthic/camera/field_of_view.h"

#include <algorithm>

namespace benthic {
namespace {

constexpr int kBorderSteps = 64;         // rays per image side when finding the widest one
constexpr double kRadiusMargin = 1.005;  // on the widest border ray's normalised radius

// The largest |(x, y)| of the rays through the image's border, squared (with the margin).
double MaxRadius2(const Camera& camera) {
  double widest = 0;
  const double w = camera.width, h = camera.height;
  for (int k = 0; k <= kBorderSteps; ++k) {
    const double t = static_cast<double>(k) / kBorderSteps;
    for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(t * w, 0), Eigen::Vector2d(t * w, h),
                                         Eigen::Vector2d(0, t * h), Eigen::Vector2d(w, t * h)}) {
      widest = std::max(widest, CameraRayFromImage(camera, pixel).head<2>().squaredNorm());
    }
  }
  return widest * kRadiusMargin * kRadiusMargin;
}

}  // namespace

FieldOfView::FieldOfView(const Camera& camera) : camera_(&camera), max_radius2_(MaxRadius2(camera)) {}

bool FieldOfView::Contains(const Eigen::Vector3d& x, Eigen::Vector2d* pixel) const {
  if (!(x.z() > 0)) return false;
  if (x.head<2>().squaredNorm() > max_radius2_ * x.z() * x.z()) return false;
  const Eigen::Vector2d p = ImageFromCamera(*camera_, x);
  if (!(p.x() >= 0 && p.y() >= 0 && p.x() <= camera_->width && p.y() <= camera_->height)) {
    return false;
  }
  if (pixel) *pixel = p;
  return true;
}

}  // namespace benthic
