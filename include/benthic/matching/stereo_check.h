#pragma once
// Checks stereo matches against a ground-truth depth map of the left image (benthic-synth's
// gt/depth), for tests and benchmarks.
//
// Each match is triangulated with the rig it is given (camera/stereo_geometry.h) and its depth
// z (left camera coordinates) compared with the ground truth at the left keypoint: bilinear
// between the four nearest pixel centres when they agree within the tolerance, else the one
// nearest to z (the keypoint straddles a depth edge). The tolerance is k sigma with
// sigma = z^2 * disparity_sigma_px / (f * b), the rig's depth precision at z.
#include <vector>

#include "benthic/camera/stereo_geometry.h"
#include "benthic/core/database.h"
#include "benthic/image/depth_map.h"

namespace benthic {

struct StereoCheck {
  int matches = 0;
  int within = 0;         // within k sigma of the ground truth
  int no_ground_truth = 0;  // the depth map is NaN there (left out of the fraction)
  double Fraction() const {
    const int judged = matches - no_ground_truth;
    return judged > 0 ? double(within) / judged : 0;
  }
};

// The depth at COLMAP pixel (u, v): bilinear between the four nearest pixel centres when they
// are all finite and within `tolerance` of each other, else NaN (nothing there, or an edge).
double BilinearDepth(const DepthMap& map, double u, double v, double tolerance);

StereoCheck CheckStereoMatches(const StereoGeometry& geometry, const Keypoints& left,
                               const Keypoints& right, const FeatureMatches& matches,
                               const DepthMap& truth, double disparity_sigma_px = 0.5,
                               double k = 3);

}  // namespace benthic
