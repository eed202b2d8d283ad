// benthic-init: creates a project from a survey's images and its calibration.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/init/init.h"

int main(int argc, char** argv) {
  benthic::InitOptions options;
  const benthic::ToolInfo info = benthic::InitToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::InitSummary s = benthic::CreateProject(options, context);
    spdlog::info("created {} project {}: {} frames, {} images{}", s.mode, context.common.project,
                 s.frames, s.images,
                 s.mode == "stereo" ? fmt::format(", baseline {:.4f} m", s.baseline_m) : "");
    spdlog::info("image root: {}", s.image_root);
    spdlog::info("COLMAP reads it too: colmap feature_extractor --database_path {}/database.db "
                 "--image_path {} (add --image_list_path with the names in the images table "
                 "when that folder holds other images too)",
                 context.common.project, s.image_root);
  });
}
