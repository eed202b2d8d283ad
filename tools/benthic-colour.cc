// benthic-colour: colour correction (Greyworld) of a project's images.
#include "benthic/colour/colour.h"
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"

int main(int argc, char** argv) {
  benthic::ColourOptions options;
  const benthic::ToolInfo info = benthic::ColourToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::ColourSummary s = benthic::CorrectColours(options, context);
    spdlog::info("colour: {} corrected, {} already done, {} bad; in {}/images/colour", s.corrected,
                 s.skipped, s.bad, context.common.project);
  });
}
