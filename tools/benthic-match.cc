// benthic-match: stereo and cross-frame matches of a project's features.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/matching/matching.h"

int main(int argc, char** argv) {
  benthic::MatchOptions options;
  const benthic::ToolInfo info = benthic::MatchToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::MatchSummary s = benthic::MatchProject(options, context);
    if (s.mode == "stereo") {
      spdlog::info("match: {} stereo frames, {} matches (depths {:.3f} to {:.3f} m; the "
                   "calibration's row error {:+.2f} px at the centre, spread {:.2f} px)",
                   s.stereo_frames, s.stereo_matches, s.min_depth, s.max_depth, s.row_error_px,
                   s.row_spread_px);
    }
    spdlog::info("match ({}): {} of {} pairs across frames verified, {} inlier matches; {} pairs "
                 "already done",
                 s.mode, s.pairs_verified, s.pairs_matched, s.verified_matches, s.skipped);
  });
}
