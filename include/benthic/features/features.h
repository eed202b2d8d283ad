#pragma once
// benthic-features: SIFT keypoints and descriptors of every image of a project.
//
// The steps, in order:
//   1. the images to read: the colour-corrected copy where benthic-colour made one (variant
//      "colour" in image_variants), else the original (--images chooses)
//   2. for each image, in parallel: decode to 8-bit grey (image/image.h), SIFT through OpenCV
//      (features/sift.h), converted to COLMAP's keypoint and descriptor layouts
//   3. each image's keypoints and descriptors written in one transaction, so that a killed run
//      leaves every image either done or untouched; images already done are skipped unless
//      --force
// An image without texture gets zero features and a warning, not a failure.
#include <string>

#include "benthic/core/options.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/features/sift.h"

namespace benthic {

struct FeaturesOptions {
  SiftOptions sift;             // detector and descriptor settings
  std::string images = "auto";  // auto (colour copy when there is one), colour, original

  void Register(OptionRegistry& registry);  // every check is a registered range
};

struct FeaturesSummary {
  int extracted = 0;       // images done by this run
  int skipped = 0;         // already had features
  int featureless = 0;     // images in which no feature was found
  long long features = 0;  // features found by this run
};

FeaturesSummary ExtractFeatures(const FeaturesOptions& options, const ToolContext& context);

// What a features run consumes: the path, size and modification time of each image it reads
// (the colour copy or the original, by --images; core/stage_run.h).
std::string FeaturesInputsDigest(const FeaturesOptions& options, const Project& project);

// benthic-features as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo FeaturesToolInfo(const FeaturesOptions& options);

}  // namespace benthic
