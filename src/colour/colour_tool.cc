// benthic-colour as a tool: its --help summary and its record hooks for --status.
#include "benthic/colour/colour.h"

#include "benthic/core/project.h"

namespace benthic {

ToolInfo ColourToolInfo(const ColourOptions&) {
  ToolInfo info{
      "benthic-colour", "colour",
      "Corrects the colour cast of a project's images (Greyworld: each channel to a common mean "
      "and spread; or white balance) and writes the copies to <project>/images/colour/, which "
      "later stages read. Originals are never changed.\n"
      "  benthic-colour --project P [--method greyworld|white-balance] "
      "[--stats per-image|per-survey] [--robust] [--clahe]"};
  info.inputs_digest = [](const Project& p) { return ColourInputsDigest(p); };
  info.missing_output = [](const Project& p) {
    std::vector<std::string> copies;
    for (const auto& v : p.Db().ReadImageVariants("colour")) copies.push_back(v.path);
    return FirstMissingFile(p, copies);
  };
  return info;
}

}  // namespace benthic
