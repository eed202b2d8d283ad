#include "benthic/camera/stereo_geometry.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>
#include <limits>

#include "benthic/core/error.h"

namespace benthic {

StereoGeometry::StereoGeometry(const StereoRig& rig) : rig_(rig) {
  Ensure(rig.BaselineM() > 0, "StereoGeometry: the rig has no baseline");
  const Eigen::Matrix3d R = rig.right_from_left.rotation.toRotationMatrix();
  const Eigen::Vector3d t = rig.right_from_left.translation;
  cv::Mat cvR, cvT;
  cv::eigen2cv(R, cvR);
  cv::eigen2cv(t, cvT);
  // Rays are undistorted already, so identity cameras suffice for the rotations; the rectified
  // focal length and principal point are set below.
  const cv::Mat I = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(I, cv::noArray(), I, cv::noArray(), cv::Size(rig.left.width, rig.left.height),
                    cvR, cvT, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1);
  cv::cv2eigen(R1, left_rect_from_camera_);
  cv::cv2eigen(R2, right_rect_from_camera_);
  focal_px_ = 0.25 * (rig.left.Fx() + rig.left.Fy() + rig.right.Fx() + rig.right.Fy());
  const Eigen::Vector2d principal = OpenCvFromColmapPixel({rig.left.Cx(), rig.left.Cy()});
  cx_ = principal.x();
  cy_ = principal.y();
  // Both rectified frames are parallel (R2 R = R1), so a point X of the left camera is at
  // R1 X in the left's and R1 X + R2 t in the right's: the offset R2 t lies along one axis.
  const Eigen::Vector3d offset = right_rect_from_camera_ * t;
  vertical_ = std::abs(offset.y()) > std::abs(offset.x());
  const double along = vertical_ ? offset.y() : offset.x();
  baseline_m_ = std::abs(along);
  disparity_sign_ = along < 0 ? 1 : -1;
}

RectifiedPoint StereoGeometry::Rectify(const Camera& camera, const Eigen::Matrix3d& rect_from_camera,
                                       const Eigen::Vector2d& pixel) const {
  return RectifyRay(rect_from_camera * CameraRayFromImage(camera, pixel));
}

RectifiedPoint StereoGeometry::RectifyLeftRay(const Eigen::Vector3d& ray, double* rectified_z) const {
  const Eigen::Vector3d rectified = left_rect_from_camera_ * (ray / ray.z());
  if (rectified_z != nullptr) *rectified_z = rectified.z();
  return RectifyRay(rectified);
}

RectifiedPoint StereoGeometry::RectifyRay(const Eigen::Vector3d& ray) const {
  const double u = focal_px_ * ray.x() / ray.z() + cx_;
  const double v = focal_px_ * ray.y() / ray.z() + cy_;
  RectifiedPoint p;
  p.row = static_cast<float>(vertical_ ? u : v);
  p.column = static_cast<float>(disparity_sign_ * (vertical_ ? v : u));
  return p;
}

Eigen::Vector2d StereoGeometry::Unrectify(const Camera& camera,
                                          const Eigen::Matrix3d& rect_from_camera, double row,
                                          double column) const {
  const double along = disparity_sign_ * column;
  const double u = vertical_ ? row : along, v = vertical_ ? along : row;
  const Eigen::Vector3d ray((u - cx_) / focal_px_, (v - cy_) / focal_px_, 1.0);
  return ImageFromCamera(camera, rect_from_camera.transpose() * ray);
}

Eigen::Vector2d StereoGeometry::LeftPixel(double row, double column) const {
  return Unrectify(rig_.left, left_rect_from_camera_, row, column);
}

Eigen::Vector2d StereoGeometry::RightPixel(double row, double column) const {
  return Unrectify(rig_.right, right_rect_from_camera_, row, column);
}

RectifiedPoint StereoGeometry::RectifyLeft(const Eigen::Vector2d& pixel) const {
  return Rectify(rig_.left, left_rect_from_camera_, pixel);
}

RectifiedPoint StereoGeometry::RectifyRight(const Eigen::Vector2d& pixel) const {
  return Rectify(rig_.right, right_rect_from_camera_, pixel);
}

Eigen::Vector3d StereoGeometry::Triangulate(const Eigen::Vector2d& left_pixel,
                                            const Eigen::Vector2d& right_pixel) const {
  const Rigid3d left_from_right = rig_.right_from_left.Inverse();
  const Eigen::Vector3d a = CameraRayFromImage(rig_.left, left_pixel).normalized();
  const Eigen::Vector3d b =
      (left_from_right.rotation * CameraRayFromImage(rig_.right, right_pixel)).normalized();
  const Eigen::Vector3d c = left_from_right.translation;  // right centre, left coordinates
  // Closest points s a and c + u b: minimise |s a - c - u b|^2.
  const double ab = a.dot(b), ac = a.dot(c), bc = b.dot(c);
  const double denominator = 1 - ab * ab;
  if (denominator < 1e-15) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double s = (ac - ab * bc) / denominator;
  const double u = (ab * ac - bc) / denominator;
  return 0.5 * (s * a + c + u * b);
}

}  // namespace benthic
