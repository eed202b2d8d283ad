#pragma once
// The calibrated geometry of a stereo rig: OpenCV's rectification (cv::stereoRectify) of the
// two cameras, so that corresponding points have equal rectified rows and a disparity that gives
// their depth, and the triangulation of a pair of pixels. Stereo matching rectifies keypoints
// with it (matching/rectified_keypoints.h); dense stereo will rectify images with it.
//
// A pixel's rectified position is its undistorted ray (camera/camera.h, exact) turned by the
// camera's rectifying rotation and projected with the common rectified focal length f:
//   u = f x/z + cx,  v = f y/z + cy     (OpenCV pixels)
// For a rig whose baseline is mostly vertical, rows and columns swap roles, so "row" below is
// the coordinate across the baseline and "column" the one along it.
// Depth (metres, along the rectified optical axis) from disparity d = column_left - column_right:
//   z = f * b / d, with b the baseline; d is positive for points in front of the rig.
#include <Eigen/Core>

#include "benthic/camera/rig.h"

namespace benthic {

struct RectifiedPoint {
  float row = 0;     // across the baseline: equal for corresponding points
  float column = 0;  // along the baseline: the disparity direction
  // For a keypoint (matching/rectified_keypoints.h); 0 for a plain pixel:
  float scale = 0;   // the keypoint's scale (pixels; 0 when the table has no shape columns)
  float angle = 0;   // the keypoint's orientation (radians)
};

class StereoGeometry {
 public:
  explicit StereoGeometry(const StereoRig& rig);

  const StereoRig& Rig() const { return rig_; }
  double FocalPx() const { return focal_px_; }      // rectified focal length
  double BaselineM() const { return baseline_m_; }  // rectified baseline
  // The rectified position of a pixel (COLMAP convention) of the left or right image.
  RectifiedPoint RectifyLeft(const Eigen::Vector2d& pixel) const;
  RectifiedPoint RectifyRight(const Eigen::Vector2d& pixel) const;
  // The rectified position of a ray in left camera coordinates (any length, z > 0), and the
  // rectified depth of the ray's point at z = 1 (`rectified_z`), so that the point at rectified
  // depth Z lies at left-camera depth Z / rectified_z. Dense stereo maps its depths with it.
  RectifiedPoint RectifyLeftRay(const Eigen::Vector3d& ray, double* rectified_z = nullptr) const;
  // The pixel (COLMAP convention) of the left or right image at a rectified position.
  Eigen::Vector2d LeftPixel(double row, double column) const;
  Eigen::Vector2d RightPixel(double row, double column) const;

  // The point (left camera coordinates, metres) nearest to both rays of a left and a right
  // pixel (COLMAP convention): the midpoint of their closest approach.
  Eigen::Vector3d Triangulate(const Eigen::Vector2d& left_pixel,
                              const Eigen::Vector2d& right_pixel) const;

  double DisparityFromDepth(double depth_m) const { return focal_px_ * baseline_m_ / depth_m; }
  double DepthFromDisparity(double disparity) const { return focal_px_ * baseline_m_ / disparity; }

 private:
  RectifiedPoint Rectify(const Camera& camera, const Eigen::Matrix3d& rectify_from_camera,
                         const Eigen::Vector2d& pixel) const;
  RectifiedPoint RectifyRay(const Eigen::Vector3d& ray_in_rectified_frame) const;
  Eigen::Vector2d Unrectify(const Camera& camera, const Eigen::Matrix3d& rectify_from_camera,
                            double row, double column) const;

  StereoRig rig_;
  Eigen::Matrix3d left_rect_from_camera_;
  Eigen::Matrix3d right_rect_from_camera_;
  double focal_px_ = 0;
  double cx_ = 0, cy_ = 0;
  double baseline_m_ = 0;
  bool vertical_ = false;     // baseline along the rectified y axis
  double disparity_sign_ = 1;  // makes disparity positive in front of the rig
};

}  // namespace benthic
