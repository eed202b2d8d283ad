// benthic-features as a tool: its --help summary and its record hooks for --status.
#include "benthic/features/features.h"

#include "benthic/core/project.h"

namespace benthic {

ToolInfo FeaturesToolInfo(const FeaturesOptions& options) {
  ToolInfo info{
      "benthic-features", "features",
      "Finds SIFT features (OpenCV) in every image of a project, on benthic-colour's corrected "
      "copies where they exist, and stores them in the database's COLMAP keypoints and "
      "descriptors tables. Images already done are skipped unless --force. The contrast "
      "threshold adapts to each image (from 0.04 down until --target-features are found) unless "
      "--contrast-threshold fixes it.\n"
      "  benthic-features --project P [--max-features N] [--target-features N] "
      "[--contrast-threshold T] [--root-sift] [--upright]"};
  info.inputs_digest = [&options](const Project& p) { return FeaturesInputsDigest(options, p); };
  return info;
}

}  // namespace benthic
