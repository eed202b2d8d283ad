// benthic-match: stereo and cross-frame matches of a project's features.
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/matching/matching.h"

int main(int argc, char** argv) {
  benthic::MatchOptions options;
  benthic::ToolInfo info{
      "benthic-match", "match",
      "Matches the features of a project's images. In a stereo project each frame's left and "
      "right images are matched along the calibrated epipolar lines within the depth range; "
      "across frames, images are matched by descriptors (FLANN) and verified by an essential "
      "matrix (USAC). Results go to the database's matches and two_view_geometries tables; "
      "pairs already done are skipped unless --force.\n"
      "  benthic-match --project P [--mono] [--pairs exhaustive|sequential|retrieval] "
      "[--min-depth M --max-depth M] [--all-images]"};
  info.inputs_digest = [](const benthic::Project& p) { return benthic::MatchInputsDigest(p.Db()); };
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
