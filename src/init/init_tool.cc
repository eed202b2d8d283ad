// benthic-init as a tool: its --help summary and its record hooks for --status.
#include "benthic/init/init.h"

#include "benthic/core/project.h"

namespace benthic {

ToolInfo InitToolInfo(const InitOptions& options) {
  ToolInfo info{
      "benthic-init", "init",
      "Creates a benthic project: a folder whose database.db (COLMAP-compatible) references the "
      "survey's images and holds the stereo rig's calibration.\n"
      "  stereo: benthic-init --project P --left DIR|GLOB --right DIR|GLOB --calibration FILE\n"
      "  mono:   benthic-init --project P --images DIR|GLOB [--calibration FILE]"};
  info.creates_project = true;
  info.inputs_digest = [&options](const Project&) { return InitInputsDigest(options); };
  return info;
}

}  // namespace benthic
