#include <cmath>

#include "benthic/core/error.h"
#include "benthic/features/features.h"

namespace benthic {

void SiftOptions::Register(OptionRegistry& r) {
  r.Add("max-features", &max_features, "keep at most this many features per image, the strongest; 0: all");
  r.Add("octave-layers", &octave_layers, "SIFT layers per octave of the scale space");
  r.Add("contrast-threshold", &contrast_threshold,
        "SIFT contrast threshold (OpenCV's; 0.02 is COLMAP's default): smaller finds more, "
        "weaker features");
  r.Add("edge-threshold", &edge_threshold, "SIFT edge threshold; larger keeps more edge-like features");
  r.Add("sigma", &sigma, "SIFT blur of the first octave");
  r.Add("root-sift", &root_sift, "RootSIFT descriptors (L1-normalised, square-rooted), as COLMAP's default");
  r.Add("upright", &upright, "no orientation: describe every feature at angle 0");
}

void SiftOptions::Check() const {
  if (max_features < 0) {
    throw BadInput("--max-features is " + std::to_string(max_features) + "; it must be >= 0");
  }
  if (octave_layers < 1 || octave_layers > 10) {
    throw BadInput("--octave-layers is " + std::to_string(octave_layers) + "; it must be 1 to 10");
  }
  const auto positive = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0) {
      throw BadInput(std::string("--") + name + " is " + std::to_string(v) + "; it must be > 0");
    }
  };
  positive("contrast-threshold", contrast_threshold);
  positive("edge-threshold", edge_threshold);
  positive("sigma", sigma);
}

void FeaturesOptions::Register(OptionRegistry& r) {
  sift.Register(r);
  r.AddChoice("images", &images, {"auto", "colour", "original"},
              "which images to read: auto (benthic-colour's copy where there is one, else the "
              "original), colour (fail where there is none) or original");
}

void FeaturesOptions::Check() const { sift.Check(); }

}  // namespace benthic
