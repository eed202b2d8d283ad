#pragma once
// The last check of stereo matches: do the two images agree, pixel by pixel, at the match's
// disparity? SIFT places a keypoint to a fraction of a pixel at best, and a fine-scale
// keypoint can be matched to a look-alike detected a pixel or two beside the true
// correspondence; both give a disparity that is off by a pixel or more.
//
// For each match, a (2 radius + 1)^2 patch is sampled around the left keypoint on the
// rectified grid (bilinear, through the exact lens model: camera/stereo_geometry.h), and the
// right image along the match's rectified row (less the calibration's row error) at
// disparities within +/- search_px of the keypoints' one, every 0.25 px. The normalised cross
// correlation peaks at the disparity the pixels agree on, refined to sub-pixel by a parabola
// through the best three. A match is kept when that peak is within max_offset_px of the
// keypoints' disparity and reaches min_ncc.
#include <vector>

#include "benthic/camera/stereo_geometry.h"
#include "benthic/core/database.h"
#include "benthic/image/image.h"
#include "benthic/matching/stereo_matcher.h"

namespace benthic {

struct PhotometricCheck {
  bool enabled = true;
  int radius_px = 2;           // patch half-size, rectified pixels (5 x 5: small at depth edges)
  double search_px = 2.0;      // disparities tried around the keypoints' one
  double max_offset_px = 0.5;  // the pixels' disparity must be this close to the keypoints'
  double min_ncc = 0.8;        // and correlate at least this well
};

FeatureMatches CheckPhotometric(const StereoGeometry& geometry, const GreyImage8& left,
                                const GreyImage8& right, const std::vector<RectifiedPoint>& lp,
                                const std::vector<RectifiedPoint>& rp, const RowOffset& offset,
                                const FeatureMatches& matches, const PhotometricCheck& check);

}  // namespace benthic
