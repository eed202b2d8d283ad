#include "benthic/matching/stereo_limits.h"

#include <algorithm>
#include <cmath>

namespace benthic {

double StereoSizeFactor(int width, int height) {
  return std::max(1.0, std::max(width, height) / kStereoReferenceSize);
}

void ApplyStereoPixelLimits(const StereoPixelLimits& limits, int width, int height,
                            StereoBand& band, PhotometricCheck& check) {
  const double s = StereoSizeFactor(width, height);
  const StereoBand reference;
  const PhotometricCheck photometric;
  const auto pick = [s](double given, double reference_px) {
    return given > 0 ? given : reference_px * s;
  };
  band.max_scale_px = pick(limits.max_scale_px, reference.max_scale_px);
  band.gradient.radius_px = pick(limits.gradient_radius_px, reference.gradient.radius_px);
  check.radius_px = limits.photometric_radius_px > 0
                        ? limits.photometric_radius_px
                        : static_cast<int>(std::lround(photometric.radius_px * s));
  check.max_offset_px = pick(limits.photometric_max_offset_px, photometric.max_offset_px);
  check.search_px = std::max(photometric.search_px * s, 2 * check.max_offset_px);
}

}  // namespace benthic
