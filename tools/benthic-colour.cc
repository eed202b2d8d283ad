// benthic-colour: colour correction (Greyworld) of a project's images.
#include "benthic/colour/colour.h"
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"

int main(int argc, char** argv) {
  benthic::ColourOptions options;
  const benthic::ToolInfo info{
      "benthic-colour", "colour",
      "Corrects the colour cast of a project's images (Greyworld: each channel to a common mean "
      "and spread; or white balance) and writes the copies to <project>/images/colour/, which "
      "later stages read. Originals are never changed.\n"
      "  benthic-colour --project P [--method greyworld|white-balance] "
      "[--stats per-image|per-survey] [--robust] [--clahe]"};
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::ColourSummary s = benthic::CorrectColours(options, context);
    spdlog::info("colour: {} corrected, {} already done, {} bad; in {}/images/colour", s.corrected,
                 s.skipped, s.bad, context.common.project);
  });
}
