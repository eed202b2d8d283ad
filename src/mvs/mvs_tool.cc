// benthic-mvs as a tool: its --help summary and its record hooks for --status.
#include "benthic/mvs/mvs.h"

#include "benthic/core/project.h"

namespace benthic {

ToolInfo MvsToolInfo(const MvsOptions&) {
  ToolInfo info{
      "benthic-mvs", "mvs",
      "Dense reconstruction on the CPU from a project's sparse model (sparse/, its refined "
      "cameras and rig): a depth map per reference view, checked against its neighbours' maps, "
      "then fused into one oriented point cloud with a per-point scale. Everything goes to "
      "<project>/dense/ in COLMAP's dense workspace layout (images/, sparse/, stereo/depth_maps, "
      "stereo/normal_maps, fused.ply, fused.ply.vis), plus benthic's own depth maps in depth/. "
      "A killed run resumes; --force redoes the maps. The stereo engine (the default for a stereo "
      "model) matches each frame's own rectified pair; patchmatch runs multi-view PatchMatch on "
      "every image.\n"
      "  benthic-mvs --project P [--engine stereo|patchmatch] [--image-range FIRST:END]"};
  info.inputs_digest = [](const Project& p) { return MvsInputsDigest(p); };
  info.missing_output = [](const Project& p) {
    return FirstMissingFile(p, {"dense/fused.ply", "dense/fused.ply.vis"});
  };
  return info;
}

}  // namespace benthic
