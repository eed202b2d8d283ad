// benthic-mvs: dense depth maps and a fused, oriented point cloud from a project's sparse model.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/mvs/mvs.h"

int main(int argc, char** argv) {
  benthic::MvsOptions options;
  const benthic::ToolInfo info = benthic::MvsToolInfo(options);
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
