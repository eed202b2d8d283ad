// benthic-features: SIFT keypoints and descriptors of a project's images.
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/features/features.h"

int main(int argc, char** argv) {
  benthic::FeaturesOptions options;
  benthic::ToolInfo info{
      "benthic-features", "features",
      "Finds SIFT features (OpenCV) in every image of a project, on benthic-colour's corrected "
      "copies where they exist, and stores them in the database's COLMAP keypoints and "
      "descriptors tables. Images already done are skipped unless --force.\n"
      "  benthic-features --project P [--max-features N] [--root-sift] [--upright]"};
  info.inputs_digest = [&](const benthic::Project& p) { return benthic::FeaturesInputsDigest(options, p); };
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::FeaturesSummary s = benthic::ExtractFeatures(options, context);
    spdlog::info("features: {} image(s) done ({} features, {} without any), {} already done",
                 s.extracted, s.features, s.featureless, s.skipped);
  });
}
