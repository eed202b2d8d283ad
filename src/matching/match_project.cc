#include <set>

#include "benthic/camera/rig.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/matching/matching.h"
#include "match_steps.h"

namespace benthic {
namespace {

// Every image that takes part must have features.
void CheckFeatures(const Project& project, const std::vector<ImageRow>& images) {
  const std::vector<ImageId> with = project.Db().ReadKeypointImageIds();
  const std::set<ImageId> have(with.begin(), with.end());
  std::vector<std::string> missing;
  for (const auto& image : images) {
    if (!have.count(image.image_id)) missing.push_back(image.name);
  }
  if (missing.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < missing.size() && i < 5; ++i) list += " " + missing[i];
  throw BadInput(project.Dir() + ": " + std::to_string(missing.size()) + " of " +
                 std::to_string(images.size()) + " images have no features (" + list +
                 (missing.size() > 5 ? " ..." : "") + " ); run benthic-features first");
}

// The matching units of each mode, in survey (frame) order.
std::vector<std::vector<ImageId>> Units(const std::vector<FrameRow>& frames, bool stereo,
                                        bool all_images) {
  std::vector<std::vector<ImageId>> units;
  for (const auto& f : frames) {
    std::vector<ImageId> unit{f.left_image_id};
    if (f.right_image_id.Valid() && (!stereo || all_images)) unit.push_back(f.right_image_id);
    units.push_back(unit);
  }
  return units;
}

}  // namespace

std::string MatchInputsDigest(const Database& db) {
  Digest digest;
  for (const auto& [id, rows] : db.ReadKeypointCounts()) {
    digest.Update(id.value);
    digest.Update(std::int64_t{rows});
  }
  return digest.Hex();
}

MatchSummary MatchProject(const MatchOptions& o, const ToolContext& tool) {
  Project project = Project::Open(tool.common.project);
  Database& db = project.Db();
  const std::string project_mode = project.Mode();
  if (o.stereo && project_mode != "stereo") {
    throw BadInput(tool.common.project + ": --stereo needs a stereo project; this one is " +
                   project_mode + " (it has no calibrated rig)");
  }
  MatchSummary summary;
  summary.mode = (project_mode == "stereo" && !o.mono) ? "stereo" : "mono";
  const bool stereo = summary.mode == "stereo";
  std::vector<FrameRow> frames = db.ReadFrames();
  const std::vector<ImageRow> images = db.ReadImages();
  if (images.empty() || frames.empty()) {
    throw BadInput(tool.common.project + ": the project has no images (was benthic-init run?)");
  }
  CheckFeatures(project, images);
  MatchContext context{db, o, tool.common.force, tool.progress, {}, {}, {}};
  for (const auto& row : db.ReadCameras()) {
    context.cameras.emplace(row.camera_id, FromCameraRow(row, db.Path()));
  }
  const std::map<ImageId, std::string> colour = project.VariantPaths("colour");
  for (const auto& image : images) {
    context.camera_of[image.image_id] = image.camera_id;
    const auto copy = colour.find(image.image_id);
    context.image_paths[image.image_id] = copy != colour.end() ? copy->second : project.ImagePath(image);
  }
  RecordStageRun(db, tool.run, MatchInputsDigest(db), [&](StageRunId) {
    if (stereo) {
      std::map<RigId, StereoGeometry> rigs;
      for (const auto& [id, rig] : ReadStereoRigs(db)) rigs.emplace(id, StereoGeometry(rig));
      const StereoStepResult s = MatchStereoFrames(context, frames, rigs);
      summary.stereo_frames = s.frames;
      summary.stereo_matches = s.matches;
      summary.skipped += s.skipped;
      summary.min_depth = s.min_depth;
      summary.max_depth = s.max_depth;
      summary.row_error_px = s.row_error_px;
      summary.row_spread_px = s.row_spread_px;
    }
    if (frames.size() >= 2 || !stereo) {
      const AcrossStepResult a =
          MatchAcrossFrames(context, Units(frames, stereo, o.all_images), !stereo);
      summary.pairs_matched = a.pairs;
      summary.pairs_verified = a.verified;
      summary.verified_matches = a.inliers;
      summary.skipped += a.skipped;
    }
    return summary.mode + ": " + std::to_string(summary.stereo_frames) + " stereo frames, " +
           std::to_string(summary.pairs_verified) + " of " +
           std::to_string(summary.pairs_matched) + " pairs verified, " +
           std::to_string(summary.skipped) + " already done";
  });
  return summary;
}

}  // namespace benthic
