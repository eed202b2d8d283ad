#include "benthic/features/features.h"

namespace benthic {

void SiftOptions::Register(OptionRegistry& r) {
  r.Add("max-features", &max_features, "keep at most this many features per image, the strongest; 0: all")
      .AtLeast(0);
  r.Add("octave-layers", &octave_layers, "SIFT layers per octave of the scale space").Range(1, 10);
  r.Add("contrast-threshold", &contrast_threshold,
        "SIFT contrast threshold (OpenCV's; 0.02 is COLMAP's default): smaller finds more, "
        "weaker features")
      .Positive();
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
