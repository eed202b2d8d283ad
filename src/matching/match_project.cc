#include <set>

#include "benthic/camera/rig.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/core/tool.h"
#include "benthic/image/image_probe.h"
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

// Options that choose which pairs a run matches, not how: a pair matched by a run that chose
// its pairs otherwise is the same.
const std::vector<std::string> kSelectionOptions = {"pairs", "overlap", "retrieval-k", "words",
                                                    "all-images"};

// The pairs in the project count as done only when they were matched with this run's options
// (less those that select pairs) from the features there now: otherwise every match is deleted
// and every pair matched again (another --mono or --stereo, other features).
void KeepOnlyTheSameWork(Database& db, const RunInfo& run, const std::string& digest) {
  if (KeepsWork(db, "match", run.options_json, digest, kSelectionOptions)) return;
  Database::Transaction transaction(db);
  if (db.CountRows("two_view_geometries") > 0 || db.CountRows("matches") > 0) {
    spdlog::info("match: the options or the features differ from those of the matches in the "
                 "project: matching every pair again");
    db.ClearMatches();
  }
  StoreWork(db, "match", run.options_json, digest, kSelectionOptions);
  transaction.Commit();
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

std::string MatchInputsDigest(const Database& db) { return FeaturesDigest(db); }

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
  if (stereo && o.photometric.enabled) CheckImagesFitTheirCameras(db, context.image_paths);
  const std::string digest = MatchInputsDigest(db);
  RecordStageRun(db, tool.run, digest, [&](StageRunId) {
    KeepOnlyTheSameWork(db, tool.run, digest);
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
