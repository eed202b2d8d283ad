#pragma once
// What stereo matching adds to the rig's rectification (camera/stereo_geometry.h): keypoint
// tables on the rectified grid, with each keypoint's scale and orientation, and the stereo
// pair's row of two_view_geometries.
#include <vector>

#include "benthic/camera/stereo_geometry.h"
#include "benthic/core/database.h"

namespace benthic {

// Rectified positions of a keypoint table of the left or right image (COLMAP's rows x 2, 4 or
// 6, COLMAP pixels), with each keypoint's scale and orientation (4 columns: x y scale
// orientation; 6: x y and the affine shape a11 a12 a21 a22).
std::vector<RectifiedPoint> RectifyLeftKeypoints(const StereoGeometry& geometry, const Keypoints& keypoints);
std::vector<RectifiedPoint> RectifyRightKeypoints(const StereoGeometry& geometry, const Keypoints& keypoints);

// The geometry of the pair (left image, right image) for two_view_geometries: calibrated,
// x_right^T F x_left = 0 in COLMAP pixels, E = [t]x R with R, t = right_from_left, and that
// pose (metric translation: the scale is known).
TwoViewGeometryRow StereoPairGeometry(const StereoGeometry& geometry, const FeatureMatches& inliers);

}  // namespace benthic
