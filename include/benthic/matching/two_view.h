#pragma once
// Geometric verification of the descriptor matches of two images with known intrinsics: an
// essential matrix by OpenCV's USAC (cv::findEssentialMat, USAC_ACCURATE: GC-RANSAC with SPRT
// and local optimisation), then the relative pose by cv::recoverPose, whose cheirality check
// removes inliers behind either camera.
//
// Keypoints enter as undistorted rays (camera/camera.h, exact); USAC sees them reprojected
// with one mean pinhole camera of the two, so that its threshold stays in pixels.
#include <Eigen/Core>
#include <vector>

#include "benthic/camera/camera.h"
#include "benthic/core/database.h"

namespace benthic {

struct VerifyOptions {
  double max_error_px = 3.0;  // USAC inlier threshold (pixels)
  double confidence = 0.999;  // USAC confidence
  int max_iterations = 10000; // USAC iteration cap
  int min_inliers = 15;       // fewer inliers: the pair is not verified
};

// A calibrated two_view_geometries row of cameras a and b whose relative pose b_from_a is
// (R, t): E = [t]x R, F = K_b^-T E K_a^-1 with each camera's pinhole matrix (COLMAP pixels).
TwoViewGeometryRow CalibratedGeometry(const Camera& camera_a, const Camera& camera_b,
                                      const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                      FeatureMatches inliers);

// The undistorted rays (x, y of z = 1) of a keypoint table (rows x >= 2, COLMAP pixels).
std::vector<Eigen::Vector2d> KeypointRays(const Camera& camera, const Keypoints& keypoints);

// A calibrated geometry (config kCalibrated, E, F, pose b_from_a with unit translation, the
// inliers), or config kDegenerate with no inliers when fewer than min_inliers survive.
TwoViewGeometryRow VerifyCalibrated(const Camera& camera_a, const std::vector<Eigen::Vector2d>& rays_a,
                                    const Camera& camera_b, const std::vector<Eigen::Vector2d>& rays_b,
                                    const FeatureMatches& matches, const VerifyOptions& options);

}  // namespace benthic
