#pragma once
// Left-right matching of one stereo frame with the calibrated geometry (no RANSAC: the
// geometry is known).
//
// A right keypoint is a candidate for a left keypoint when, in rectified coordinates
// (camera/stereo_geometry.h), its row is within +/- band_px of the left one's less the
// calibration's measured row error (RowOffset, below) and its disparity lies in
// [min_disparity, max_disparity] (the depth range). The two cameras of a rig look the same way
// from nearly the same place, so a feature keeps its size and orientation from left to right:
// a match whose SIFT scales differ by more than max_scale_ratio, or whose orientations differ
// by more than max_angle_deg, is dropped after the tests below (dropping such candidates
// before would weaken the ratio test, which needs every look-alike); so is a match of coarse
// keypoints (scale above max_scale_px), whose positions, and so disparities, are too loose for
// metric depth. Among the candidates the
// nearest descriptor must pass the ratio test against the second nearest and the absolute
// distance limit, and the left keypoint must also be the nearest candidate of that right
// keypoint (mutual best). A lone candidate passes the ratio test.
#include <vector>

#include "benthic/camera/stereo_geometry.h"
#include "benthic/core/database.h"

namespace benthic {

// The rows of true correspondences differ by what the calibration gets wrong (a principal point
// off by 2 px moves every epipolar line by 2 px): row_left - row_right = a + b * column + c * row
// of the left point, fitted to a first pass of matches (zero for an exact calibration).
struct RowOffset {
  double a = 0, b = 0, c = 0;
  double At(const RectifiedPoint& left) const { return a + b * left.column + c * left.row; }
};

// The disparity-gradient limit (Burt and Julesz): two matches of one surface a few pixels apart
// have disparities that differ by less than their distance, |d1 - d2| < limit * |p1 - p2|
// (left image positions, rectified). A match is kept when it has at least min_neighbours other
// matches within radius_px and at least half of them agree with it so: depth edges are few,
// and a mismatch along the epipolar line disagrees with every neighbour. An isolated match
// cannot be confirmed and is dropped.
struct DisparityGradient {
  bool enabled = true;
  double radius_px = 80;  // neighbourhood (rectified pixels)
  int min_neighbours = 2;  // fewer matches within the radius: the match is dropped
  double limit = 0.3;     // largest disparity change per pixel: about 0.17 per unit of surface
                          // slope at z = 1.5 b (d' = -(b / z) dz/dX)
};

struct StereoBand {
  RowOffset offset;            // the calibration's row error, removed before the band test
  double band_px = 2.0;        // half-width of the band around the epipolar line (rectified px)
  double min_disparity = 0;    // rectified px; > 0 (finite depth)
  double max_disparity = 1e9;  // rectified px
  double ratio = 0.8;          // nearest / second-nearest descriptor distance must be below
  double max_distance = 0.7;   // descriptor distance limit (unit descriptors, 0..2)
  bool mutual = true;          // keep only mutual best candidates
  double max_scale_ratio = 1.4;  // larger / smaller keypoint scale of a match
  double max_angle_deg = 20;     // orientation difference of a match
  double max_scale_px = 8;       // coarser keypoints (SIFT scale, pixels) are not matched
  DisparityGradient gradient;    // the final check of the matches against each other
};

// What each test of MatchStereo (and the photometric check after it) took from one frame.
struct StereoFilterCounts {
  int candidates = 0;   // matches that passed the band and the descriptor tests
  int coarse = 0;       // dropped: a keypoint coarser than max_scale_px
  int shape = 0;        // dropped: scales or orientations differ (max_scale_ratio, max_angle_deg)
  int gradient = 0;     // dropped by the disparity-gradient check
  int photometric = 0;  // dropped by the photometric check (counted by its caller)
  int kept = 0;         // what is left

  StereoFilterCounts& operator+=(const StereoFilterCounts& other);
};

// Applies the disparity-gradient check to matches (left index, right index).
FeatureMatches FilterByDisparityGradient(const FeatureMatches& matches,
                                         const std::vector<RectifiedPoint>& left,
                                         const std::vector<RectifiedPoint>& right,
                                         const DisparityGradient& gradient);

FeatureMatches MatchStereo(const std::vector<RectifiedPoint>& left, const Descriptors& left_desc,
                           const std::vector<RectifiedPoint>& right,
                           const Descriptors& right_desc, const StereoBand& band,
                           StereoFilterCounts* counts = nullptr);

}  // namespace benthic
