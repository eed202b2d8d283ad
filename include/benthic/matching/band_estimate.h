#pragma once
// What a first pass of stereo matches tells about the rig and the scene, so that the final
// pass searches the right band: the calibration's row error (the rows of correspondences
// differ by a + b * column + c * row instead of 0: principal points, focal lengths and the
// rotation are never exact) and the scene's depth range.
//
// The row model is fitted by least squares, then refitted to the samples within 3 robust sigma
// (1.4826 x the median absolute residual, at least 0.1 px) of it, three times over; the depth
// range is the 0.5 % and 99.5 % depth quantiles widened 1.5 times.
#include <vector>

#include "benthic/matching/stereo_matcher.h"

namespace benthic {

struct BandSample {
  RectifiedPoint left;    // the left keypoint, rectified
  double row_difference;  // left row - right row
  double depth;           // metres
};

struct BandEstimate {
  RowOffset offset;         // the calibration's row error
  double row_spread_px = 0;  // robust sigma of the row residuals after the model
  int inliers = 0;          // samples within 3 sigma of the model
  double min_depth = 0, max_depth = 0;
};

// Needs at least 10 samples (throws BadInput otherwise).
BandEstimate EstimateBand(const std::vector<BandSample>& samples);

}  // namespace benthic
