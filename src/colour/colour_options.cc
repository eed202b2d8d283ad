#include <cmath>

#include "benthic/colour/colour.h"
#include "benthic/core/error.h"

namespace benthic {

void ColourOptions::Register(OptionRegistry& r) {
  r.AddChoice("method", &method, {"greyworld", "white-balance"},
              "greyworld (each channel to a common mean and spread) or white-balance (equal "
              "channel means only)");
  r.AddChoice("stats", &stats, {"per-image", "per-survey"},
              "statistics of each image, or of all images of a camera (overlapping images agree)");
  r.Add("target-mean", &target_mean, "greyworld: the mean each channel is brought to, in [0, 1]");
  r.Add("target-std", &target_std,
        "greyworld: the standard deviation each channel is given (or the widest channel's, "
        "when wider: contrast is never lowered)");
  r.Add("robust", &statistics.robust,
        "robust statistics: trimmed, ignoring saturated pixels and a border");
  r.Add("trim", &statistics.trim, "robust: fraction of values cut from each end of a channel");
  r.Add("saturation", &statistics.saturation,
        "robust: ignore pixels with any channel at or above this value (of 1)");
  r.Add("border", &statistics.border,
        "robust: fraction of the width and height ignored at each side (vignetting)");
  r.Add("clahe", &clahe, "contrast-limited adaptive histogram equalisation of the lightness");
  r.Add("clahe-clip", &clahe_clip, "CLAHE contrast limit");
  r.Add("clahe-tiles", &clahe_tiles, "CLAHE tiles along each side of the image");
  r.Add("skip-bad", &skip_bad,
        "record unreadable images in the database and go on, instead of stopping");
}

void ColourOptions::Check() const {
  const auto range = [](const char* name, double v, double lo, double hi) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw BadInput(std::string("--") + name + " is " + std::to_string(v) + "; it must be in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  };
  range("target-mean", target_mean, 0.0, 1.0);
  range("target-std", target_std, 1e-3, 0.5);
  range("trim", statistics.trim, 0.0, 0.49);
  range("saturation", statistics.saturation, 0.01, 1.0);
  range("border", statistics.border, 0.0, 0.45);
  range("clahe-clip", clahe_clip, 0.1, 100.0);
  if (clahe_tiles < 1 || clahe_tiles > 64) {
    throw BadInput("--clahe-tiles is " + std::to_string(clahe_tiles) + "; it must be 1 to 64");
  }
}

}  // namespace benthic
