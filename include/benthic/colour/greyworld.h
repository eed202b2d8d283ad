#pragma once
// Greyworld colour correction: each colour channel is treated on its own. Its mean and standard
// deviation are measured, and a gain and offset bring every channel to the same target mean
// and spread (which also raises the contrast of a flat underwater image):
//
//   out_c = clamp(gain_c * in_c + offset_c, 0, 1),
//   gain_c = spread / std_c,   offset_c = target_mean - gain_c * mean_c,
//   spread = max(target_std, max_c std_c)      (the correction never lowers the contrast)
//
// A channel with no spread (std_c ~ 0) keeps gain 1 and only moves to the target mean. The
// white-balance variant equalises the means only: gain_c = mean of the channel means / mean_c.
//
// Statistics can be robust: pixels with any channel at or above `saturation` and a border of
// the image are ignored, and the mean and std are taken between the `trim` and 1 - `trim`
// quantiles of each channel. Samples are in [0, 1] (8- and 16-bit images alike).
#include <array>
#include <cstdint>
#include <vector>

#include "benthic/water/water.h"

namespace benthic {

class Image;

struct StatsOptions {
  bool robust = false;      // trimmed statistics, ignoring saturated pixels and the border
  double trim = 0.01;       // robust: fraction cut from each end of each channel's values
  double saturation = 0.98; // robust: a pixel with any channel at or above this is ignored
  double border = 0.02;     // robust: fraction of the width and height ignored at each side
};

// Per-channel statistics gathered from one or more images (mergeable for per-survey
// statistics): sums for the plain mean and std, a histogram for the robust ones (filled only
// when Add is given robust options; Mean and Std must then be asked with robust options too).
class ChannelStats {
 public:
  static constexpr int kBins = 4096;
  ChannelStats();
  void Add(const Image& image, const StatsOptions& options);
  void Merge(const ChannelStats& other);
  std::int64_t Count() const { return count_; }
  // Channel c's mean and standard deviation (robust: from the trimmed histogram).
  double Mean(int c, const StatsOptions& options) const;
  double Std(int c, const StatsOptions& options) const;

 private:
  std::int64_t count_ = 0;
  std::array<double, 3> sum_{}, sum2_{};
  std::array<std::vector<std::int64_t>, 3> histogram_;
};

struct ChannelTransform {
  double gain = 1.0;
  double offset = 0.0;
};
using ColourTransform = std::array<ChannelTransform, 3>;

ColourTransform GreyworldTransform(const ChannelStats& stats, const StatsOptions& options,
                                   double target_mean, double target_std);
ColourTransform WhiteBalanceTransform(const ChannelStats& stats, const StatsOptions& options);

// Applies the transform to the first three channels (others, such as alpha, are kept), clipping
// to [0, 1].
void ApplyTransform(const ColourTransform& transform, Image& image);

// The range-based correction, for when the distance to the surface is known per pixel
// (texturing, after dense reconstruction): each pixel's linear value is inverted through the
// water model, R = (I - S(d)) / (T(d) T(d_light)), with d the pixel's range (metres along its
// ray) and d_light = light_factor * d (1: lights beside the camera; 0: daylight from above is
// not modelled). Samples are linear; a pixel with no range (NaN or <= 0) is left as it is.
// Values are not clipped: the caller scales them.
void RestoreWithRange(Image& image, const std::vector<float>& range_m,
                      const WaterProperties& water, double light_factor = 1.0);

// Contrast-limited adaptive histogram equalisation (OpenCV's CLAHE) of the lightness in CIE Lab,
// leaving the chroma alone.
void EqualiseLightness(Image& image, double clip_limit, int tiles);

}  // namespace benthic
