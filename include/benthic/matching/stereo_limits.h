#pragma once
// The stereo filters' limits that are lengths in pixels, for a rig's image size.
//
// Each of them measures image structure: the coarsest keypoint scale whose position is fine
// enough for metric depth (--max-scale), the neighbourhood in which matches confirm each
// other's disparity (--gradient-radius), the patch that judges a match (--photometric-radius)
// and how far the patches' disparity may lie from the keypoints' (--photometric-max-offset,
// with the search range around it). On a larger image of the same view every one of them
// grows in proportion: keypoints of the same structure are detected at a larger scale, with
// a position error as many pixels larger, and the features (capped per image) lie farther
// apart. Their reference values (StereoBand's and PhotometricCheck's defaults) were measured on
// the synthetic surveys at full size, 1360 px wide; smaller images keep them (a keypoint scale
// or a patch cannot shrink below a few pixels), larger ones get them times
// larger side / kStereoReferenceSize. A limit given (non-zero) is used as given at every size.
#include "benthic/matching/photometric_check.h"
#include "benthic/matching/stereo_matcher.h"

namespace benthic {

constexpr double kStereoReferenceSize = 1360;  // px: the larger image side of the references

// The limits as the options give them: 0 scales the reference value with the image size.
struct StereoPixelLimits {
  double max_scale_px = 0;             // StereoBand::max_scale_px
  double gradient_radius_px = 0;       // StereoBand::gradient.radius_px
  int photometric_radius_px = 0;       // PhotometricCheck::radius_px
  double photometric_max_offset_px = 0;  // PhotometricCheck::max_offset_px (its search_px
                                         // scales with the references)
};

// max(1, larger side / kStereoReferenceSize).
double StereoSizeFactor(int width, int height);

// Sets the band's and the check's pixel limits for images of width x height.
void ApplyStereoPixelLimits(const StereoPixelLimits& limits, int width, int height,
                            StereoBand& band, PhotometricCheck& check);

}  // namespace benthic
