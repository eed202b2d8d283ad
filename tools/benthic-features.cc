// benthic-features: SIFT keypoints and descriptors of a project's images.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/features/features.h"

int main(int argc, char** argv) {
  benthic::FeaturesOptions options;
  const benthic::ToolInfo info = benthic::FeaturesToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::FeaturesSummary s = benthic::ExtractFeatures(options, context);
    spdlog::info("features: {} image(s) done ({} features, {} without any), {} already done",
                 s.extracted, s.features, s.featureless, s.skipped);
  });
}
