// benthic-sfm: camera poses and sparse 3D points from a project's verified matches.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/sfm/sfm.h"

int main(int argc, char** argv) {
  benthic::SfmOptions options;
  const benthic::ToolInfo info = benthic::SfmToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::SfmSummary s = benthic::RunSfm(options, context);
    const benthic::ModelStatistics& m = s.statistics;
    spdlog::info("sfm ({}): {} images{} registered, {} points, mean track length {:.2f}, mean "
                 "reprojection error {:.3f} px", s.mode, m.images,
                 m.frames > 0 ? fmt::format(" ({} frames of {})", m.frames, s.input_frames) : "",
                 m.points, m.mean_track_length, m.mean_reprojection_px);
    if (m.frames > 0) {
      spdlog::info("sfm: scale check: the mean distance between left and right centres is "
                   "{:.6f} m; the calibrated baseline is {:.6f} m{}", m.mean_baseline_m,
                   m.calibrated_baseline_m,
                   options.mapper.bundle.refine_rig
                       ? fmt::format(" (refined by --refine-rig to {:.6f} m)", m.rig_baseline_m)
                       : "");
    }
    if (!s.unregistered.empty()) {
      std::string names;
      for (std::size_t i = 0; i < s.unregistered.size() && i < 10; ++i) names += " " + s.unregistered[i];
      spdlog::warn("sfm: {} frame(s) not registered:{}{}", s.unregistered.size(), names,
                   s.unregistered.size() > 10 ? " ..." : "");
    }
    spdlog::info("sfm: model written to {}", s.sparse_dir);
  });
}
