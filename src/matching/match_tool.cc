// benthic-match as a tool: its --help summary and its record hooks for --status.
#include "benthic/matching/matching.h"

#include "benthic/core/project.h"

namespace benthic {

ToolInfo MatchToolInfo(const MatchOptions&) {
  ToolInfo info{
      "benthic-match", "match",
      "Matches the features of a project's images. In a stereo project each frame's left and "
      "right images are matched along the calibrated epipolar lines within the depth range; "
      "across frames, images are matched by descriptors (FLANN) and verified by an essential "
      "matrix (USAC). Results go to the database's matches and two_view_geometries tables; "
      "pairs already done are skipped unless --force.\n"
      "  benthic-match --project P [--mono] [--pairs exhaustive|sequential|retrieval] "
      "[--min-depth M --max-depth M] [--all-images]"};
  info.inputs_digest = [](const Project& p) { return MatchInputsDigest(p.Db()); };
  return info;
}

}  // namespace benthic
