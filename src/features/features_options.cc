#include "benthic/features/features.h"

namespace benthic {

void SiftOptions::Register(OptionRegistry& r) {
  r.Add("max-features", &max_features, "keep at most this many features per image, the strongest; 0: all")
      .AtLeast(0);
  r.Add("octave-layers", &octave_layers, "SIFT layers per octave of the scale space").Range(1, 10);
  r.Add("contrast-threshold", &contrast_threshold,
        "SIFT contrast threshold (OpenCV's; 0.02 is COLMAP's default), fixed for every image: "
        "smaller finds more, weaker features; 0: adaptive per image, from 0.04 down by steps of "
        "sqrt(2) until --target-features are found or --min-contrast-threshold is reached")
      .AtLeast(0);
  r.Add("target-features", &target_features,
        "adaptive threshold (--contrast-threshold 0): the features an image should give (at "
        "most --max-features); images with fewer at 0.04 are searched again at lower thresholds")
      .AtLeast(1);
  r.Add("min-contrast-threshold", &min_contrast_threshold,
        "adaptive threshold (--contrast-threshold 0): the lowest threshold tried")
      .Above(0)
      .AtMost(kAdaptiveContrastStart);
  r.Add("edge-threshold", &edge_threshold, "SIFT edge threshold; larger keeps more edge-like features")
      .Positive();
  // Above 20 pixels the first octave's Gaussian kernel overflows OpenCV's (an assertion).
  r.Add("sigma", &sigma, "SIFT blur of the first octave, pixels").Above(0).AtMost(20);
  r.Add("root-sift", &root_sift, "RootSIFT descriptors (L1-normalised, square-rooted), as COLMAP's default");
  r.Add("upright", &upright, "no orientation: describe every feature at angle 0");
}

void FeaturesOptions::Register(OptionRegistry& r) {
  sift.Register(r);
  r.AddChoice("images", &images, {"auto", "colour", "original"},
              "which images to read: auto (benthic-colour's copy where there is one, else the "
              "original), colour (fail where there is none) or original");
}

}  // namespace benthic
