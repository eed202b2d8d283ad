#pragma once
// A depth map against the true depths of its image (benthic-synth's gt/depth, in the original,
// distorted image): what benchmarks/mvs and the tests measure.
//
// Each pixel of the undistorted map is mapped to the original image through the view's own
// cameras (its ray, then the model's distortion) and compared with the true depth there
// (nearest pixel); both are depths along the same optical axis, which undistortion keeps.
#include <cstddef>

#include "benthic/camera/camera.h"
#include "benthic/image/depth_map.h"

namespace benthic {

struct DepthAccuracy {
  std::size_t true_pixels = 0;      // undistorted pixels with a true depth
  std::size_t estimated = 0;        // of those, with an estimated depth
  double completeness = 0;          // estimated / true_pixels
  double median_relative = 0;       // median |estimate - truth| / truth
  double within_1_percent = 0;      // share of the estimated within 1 % of the truth
  double mean_relative = 0;
};

// The true depths resampled into the undistorted `pinhole` camera (nearest pixel of `truth`, an
// image of `source`; NaN where the ray leaves it or the truth has none).
DepthMap TrueDepthInView(const Camera& pinhole, const DepthMap& truth, const Camera& source);

// `estimate` is in `pinhole` (the undistorted camera), `truth` in `source` (the original).
// Pixels within `border` of the edge of the undistorted image are left out.
DepthAccuracy CompareWithTrueDepth(const DepthMap& estimate, const Camera& pinhole,
                                   const DepthMap& truth, const Camera& source, int border = 0);

}  // namespace benthic
