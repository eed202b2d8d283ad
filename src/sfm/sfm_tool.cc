// benthic-sfm as a tool: its --help summary and its record hooks for --status.
#include "benthic/sfm/sfm.h"

#include "benthic/core/project.h"

namespace benthic {

ToolInfo SfmToolInfo(const SfmOptions& options) {
  ToolInfo info{
      "benthic-sfm", "sfm",
      "Incremental structure from motion on a project's verified matches. Stereo mode solves "
      "one rig pose per frame with the calibrated baseline held fixed, so the model is metric; "
      "mono mode treats every image as its own camera (arbitrary scale). The largest model is "
      "written to <project>/sparse/ in COLMAP's text format with benthic's rig file and "
      "statistics.json. --import-colmap DIR brings a COLMAP sparse model into sparse/ instead.\n"
      "  benthic-sfm --project P [--mode stereo|mono] [--all-models] [--import-colmap DIR]"};
  info.inputs_digest = [&options](const Project& p) { return SfmInputsDigest(options, p); };
  info.missing_output = [](const Project& p) {
    return FirstMissingFile(p, {"sparse/cameras.txt", "sparse/images.txt", "sparse/points3D.txt"});
  };
  return info;
}

}  // namespace benthic
