#include "benthic/colour/colour.h"

namespace benthic {

void ColourOptions::Register(OptionRegistry& r) {
  r.AddChoice("method", &method, {"greyworld", "white-balance"},
              "greyworld (each channel to a common mean and spread) or white-balance (equal "
              "channel means only)");
  r.AddChoice("stats", &stats, {"per-image", "per-survey"},
              "statistics of each image, or of all images of a camera (overlapping images agree)");
  r.Add("target-mean", &target_mean, "greyworld: the mean each channel is brought to")
      .Range(0, 1);
  r.Add("target-std", &target_std,
        "greyworld: the standard deviation each channel is given (or the widest channel's, "
        "when wider: contrast is never lowered)")
      .Range(1e-3, 0.5);
  r.Add("robust", &statistics.robust,
        "robust statistics: trimmed, ignoring saturated pixels and a border");
  r.Add("trim", &statistics.trim, "robust: fraction of values cut from each end of a channel")
      .Range(0, 0.49);
  r.Add("saturation", &statistics.saturation,
        "robust: ignore pixels with any channel at or above this value (of 1)")
      .Range(0.01, 1);
  r.Add("border", &statistics.border,
        "robust: fraction of the width and height ignored at each side (vignetting)")
      .Range(0, 0.45);
  r.Add("clahe", &clahe, "contrast-limited adaptive histogram equalisation of the lightness");
  r.Add("clahe-clip", &clahe_clip, "CLAHE contrast limit").Range(0.1, 100);
  r.Add("clahe-tiles", &clahe_tiles, "CLAHE tiles along each side of the image").Range(1, 64);
  r.Add("skip-bad", &skip_bad,
        "record unreadable images in the database and go on, instead of stopping");
}

}  // namespace benthic
