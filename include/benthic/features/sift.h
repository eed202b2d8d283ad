#pragma once
// SIFT keypoints and descriptors of one image, through OpenCV's cv::SIFT, converted to COLMAP's
// storage layout so that `colmap` matches them like its own:
//   keypoints    float32 rows x 6: x, y (COLMAP pixels: the top-left pixel's centre is 0.5, 0.5)
//                and the affine shape a11 a12 a21 a22 = scale * [cos o, -sin o; sin o, cos o],
//                scale = OpenCV's size / 2, o = OpenCV's angle in radians
//   descriptors  uint8 rows x 128: the unit-length descriptor (SIFT's own normalisation, or
//                RootSIFT: L1-normalised, square-rooted) times 512, rounded, clamped at 255
//                (COLMAP's FeatureDescriptorsToUnsignedByte rule)
// OpenCV drops extrema whose DoG contrast is below contrast_threshold / octave_layers (on
// [0, 1] images): its default 0.04 is twice COLMAP's default peak threshold (0.02 / 3), so
// --contrast-threshold 0.02 finds about as many features as colmap feature_extractor.
// A fixed threshold finds few features in small or low-contrast images (a median of 187 in the
// low-cost rig's 676 x 381 tank images at 0.04), so by default (contrast_threshold 0) the threshold adapts per image:
// 0.04 first, then lower by steps of sqrt(2) until target_features are found (at most
// max_features) or min_contrast_threshold is reached. An image that reaches the target at
// 0.04 gets exactly the features of a fixed 0.04.
#include <vector>

#include "benthic/core/database.h"
#include "benthic/core/options.h"
#include "benthic/image/image.h"

namespace benthic {

struct SiftOptions {
  int max_features = 8192;          // keep at most this many, the strongest first; 0: all
  int octave_layers = 3;            // layers per octave of the scale space
  double contrast_threshold = 0;    // OpenCV's, fixed; 0: adaptive per image (above)
  int target_features = 500;        // adaptive: lower the threshold until this many are found
  double min_contrast_threshold = 0.005;  // adaptive: the lowest threshold tried
  double edge_threshold = 10;       // larger keeps more edge-like features
  double sigma = 1.6;               // blur of the first octave
  bool root_sift = true;            // RootSIFT descriptors (COLMAP's default normalisation)
  bool upright = false;             // no orientation: every feature at angle 0

  void Register(OptionRegistry& registry);  // every check is a registered range
};

struct FeatureSet {
  Keypoints keypoints;      // rows x 6, COLMAP's layout (above)
  Descriptors descriptors;  // rows x 128
  double contrast_threshold = 0;  // the threshold that found them
};

// The adaptive thresholds, in the order tried: kAdaptiveContrastStart, then each 1/sqrt(2) of
// the one before while above `lowest`, then `lowest`.
constexpr double kAdaptiveContrastStart = 0.04;
std::vector<double> AdaptiveContrastThresholds(double lowest);

// Detects and describes; an image without texture gives an empty set.
FeatureSet ExtractSift(const GreyImage8& image, const SiftOptions& options);

}  // namespace benthic
