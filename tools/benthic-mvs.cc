// benthic-mvs: dense depth maps and a fused, oriented point cloud from a project's sparse model.
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/mvs/mvs.h"

int main(int argc, char** argv) {
  benthic::MvsOptions options;
  benthic::ToolInfo info{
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
  info.inputs_digest = [](const benthic::Project& p) { return benthic::MvsInputsDigest(p); };
  info.missing_output = [](const benthic::Project& p) {
    return benthic::FirstMissingFile(p, {"dense/fused.ply", "dense/fused.ply.vis"});
  };
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::MvsSummary s = benthic::RunMvs(options, context);
    spdlog::info("mvs ({} engine): {} depth maps, {} computed, {} reused", s.engine, s.views,
                 s.computed, s.reused);
    if (s.raw_pixels > 0) {
      spdlog::info("mvs: the multi-view check kept {:.1f} % of {} depths",
                   100.0 * static_cast<double>(s.filtered_pixels) / static_cast<double>(s.raw_pixels),
                   s.raw_pixels);
    }
    if (s.fused) {
      spdlog::info("mvs: fused {} points ({} of {} depths' points seen by too few images dropped) "
                   "into {}/fused.ply", s.fusion.points, s.fusion.dropped, s.fusion.pixels,
                   s.dense_dir);
    } else {
      spdlog::info("mvs: not fused yet: run the other image ranges (or benthic-mvs without "
                   "--image-range) to fuse");
    }
  });
}
