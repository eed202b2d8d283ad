// benthic-colour: colour correction (Greyworld) of a project's images.
#include "benthic/colour/colour.h"
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"

int main(int argc, char** argv) {
  benthic::ColourOptions options;
  benthic::ToolInfo info{
      "benthic-colour", "colour",
      "Corrects the colour cast of a project's images (Greyworld: each channel to a common mean "
      "and spread; or white balance) and writes the copies to <project>/images/colour/, which "
      "later stages read. Originals are never changed.\n"
      "  benthic-colour --project P [--method greyworld|white-balance] "
      "[--stats per-image|per-survey] [--robust] [--clahe]"};
  info.inputs_digest = [](const benthic::Project& p) { return benthic::ColourInputsDigest(p); };
  info.missing_output = [](const benthic::Project& p) {
    std::vector<std::string> copies;
    for (const auto& v : p.Db().ReadImageVariants("colour")) copies.push_back(v.path);
    return benthic::FirstMissingFile(p, copies);
  };
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::ColourSummary s = benthic::CorrectColours(options, context);
    spdlog::info("colour: {} corrected, {} already done, {} bad; in {}/images/colour", s.corrected,
                 s.skipped, s.bad, context.common.project);
  });
}
