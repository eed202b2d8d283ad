#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "benthic/core/atomic_file.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/image/image_probe.h"
#include "benthic/model/colmap_model.h"
#include "benthic/sfm/import_model.h"
#include "benthic/sfm/point_colours.h"
#include "benthic/sfm/sfm.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string ModeOf(const SfmOptions& o, const Project& project) {
  const std::string project_mode = project.Mode();
  if (o.mode == "stereo" && project_mode != "stereo") {
    throw BadInput(project.Dir() + ": --mode stereo needs a stereo project; this one is " +
                   project_mode + " (it has no calibrated rig): use --mode mono");
  }
  return o.mode == "auto" ? project_mode : o.mode;
}

// The matches must have been made from the features in the project now (benthic-features may
// have run since benthic-match; a database without a record of it, COLMAP's, is taken as it is).
void CheckMatchesAreCurrent(const Database& db) {
  const std::optional<std::string> matched_from = StoredWorkInputs(db, "match");
  if (matched_from && db.CountRows("two_view_geometries") > 0 && *matched_from != FeaturesDigest(db)) {
    throw BadInput(db.Path() + ": the matches were made from other features than those in the "
                   "project (benthic-features ran after benthic-match): rerun benthic-match");
  }
}

void CheckInput(const SfmInput& input, const std::string& db_path) {
  if (input.frames.size() < 2) {
    throw BadInput(db_path + ": structure from motion needs at least two " +
                   std::string(input.stereo ? "frames" : "images") + " with features; this "
                   "project has " + std::to_string(input.frames.size()));
  }
  if (input.pairs.empty()) {
    throw BadInput(db_path + ": no verified matches (two_view_geometries is empty or below "
                   "--min-pair-inliers): run benthic-match first");
  }
  bool across = false;
  for (const SfmPair& pair : input.pairs) {
    const ImageId a = pair.a, b = pair.b;
    across = across || input.images.at(a).frame_id != input.images.at(b).frame_id;
  }
  if (!across) {
    throw BadInput(db_path + ": only stereo matches, none across frames: run benthic-match with "
                   "--pairs exhaustive, sequential or retrieval");
  }
}

// What a killed run left beside sparse/: its new model (.sparse.tmp-<pid>, removed) and, when it
// was killed between the two renames of WriteModels, the previous model (.sparse.old-<pid>, put
// back as sparse/ when there is none, else removed).
void RecoverKilledRuns(const std::string& project_dir) {
  const fs::path sparse = fs::path(project_dir) / "sparse";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(project_dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool pending = name.rfind(".sparse.tmp-", 0) == 0, old = name.rfind(".sparse.old-", 0) == 0;
    if (!pending && !old) continue;
    const long pid = std::strtol(name.c_str() + 12, nullptr, 10);
    if (pid == getpid() || (pid > 0 && kill(pid, 0) == 0)) continue;
    std::error_code moving;
    if (old && !fs::exists(sparse)) {
      fs::rename(entry.path(), sparse, moving);
      spdlog::info("sfm: put back the model a killed run had moved aside ({})", name);
    } else {
      fs::remove_all(entry.path(), moving);
    }
  }
}

// Writes the models into a new folder beside sparse/, then puts it in place.
void WriteModels(const std::string& project_dir, const std::vector<Reconstruction>& models,
                 const std::string& statistics) {
  const fs::path sparse = fs::path(project_dir) / "sparse";
  const fs::path pending = fs::path(project_dir) / (".sparse.tmp-" + std::to_string(getpid()));
  fs::remove_all(pending);
  WriteColmapTextModel(pending.string(), models.front());
  WriteFileAtomic((pending / "statistics.json").string(), statistics + "\n");
  for (std::size_t m = 1; m < models.size(); ++m) {
    WriteColmapTextModel((pending / "models" / std::to_string(m)).string(), models[m]);
  }
  const fs::path old = fs::path(project_dir) / (".sparse.old-" + std::to_string(getpid()));
  if (fs::exists(sparse)) fs::rename(sparse, old);
  fs::rename(pending, sparse);
  fs::remove_all(old);
}

// An imported COLMAP model: in a stereo project, scaled to metres by the calibrated baseline.
// COLMAP posed every image on its own, so its right cameras are not right_from_left times the
// left ones: the model keeps COLMAP's poses (scaled) and is written without frames or rig.
Reconstruction Import(const Database& db, const std::string& dir) {
  ImportSummary summary;
  Reconstruction model = ImportColmapModel(db, dir, &summary);
  if (summary.num_frames > 0 && summary.mean_frame_baseline > 0) {
    const double scale = summary.mean_calibrated_baseline_m / summary.mean_frame_baseline;
    for (auto& [id, image] : model.images) image.cam_from_world.translation *= scale;
    for (auto& [id, point] : model.points) point.xyz *= scale;
    spdlog::info("sfm: imported model scaled by {:.6f} to metres (the mean left-right distance of "
                 "its {} stereo frames against the calibrated baseline {:.4f} m)", scale,
                 summary.num_frames, summary.mean_calibrated_baseline_m);
  } else if (db.Meta("mode").value_or("mono") == "stereo") {  // Project::Mode()'s rule
    spdlog::warn("sfm: no stereo frame has both images in the imported model: its scale is "
                 "COLMAP's, not metres");
  }
  model.frames.clear();
  model.rigs.clear();
  spdlog::info("sfm: imported {} images and {} points from {}", model.images.size(),
               model.points.size(), dir);
  return model;
}

// statistics.json's self_calibration and calibration_check (docs/sfm.md).
void AddIntrinsicsReport(const IntrinsicsReport& report, nlohmann::json& statistics) {
  nlohmann::json self = nlohmann::json::array(), checks = nlohmann::json::array();
  for (const SelfCalibrationResult& r : report.self_calibration) {
    self.push_back({{"camera_id", r.camera_id.value}, {"initial_focal_px", r.initial_focal_px},
                    {"focal_px", r.focal_px}, {"focal_std_px", r.focal_std_px}, {"cx", r.cx},
                    {"cy", r.cy}, {"cx_std_px", r.cx_std_px}, {"cy_std_px", r.cy_std_px},
                    {"k1", r.k1}, {"k2", r.k2}, {"k1_std", r.k1_std}, {"k2_std", r.k2_std},
                    {"p1", r.p1}, {"p2", r.p2}, {"p1_std", r.p1_std}, {"p2_std", r.p2_std},
                    {"coverage", r.coverage}, {"covariance", r.covariance},
                    {"unconstrained", r.unconstrained}});
  }
  for (const CalibrationCheckResult& r : report.checks) {
    checks.push_back({{"camera_id", r.camera_id.value}, {"focal_px", r.focal_px},
                      {"preferred_focal_px", r.preferred_focal_px},
                      {"preferred_focal_std_px", std::isfinite(r.preferred_focal_std_px)
                                                     ? nlohmann::json(r.preferred_focal_std_px)
                                                     : nlohmann::json(nullptr)},
                      {"conclusive", r.conclusive},
                      {"focal_change", r.focal_change}, {"error_px", r.error_px},
                      {"preferred_error_px", r.preferred_error_px}, {"warn", r.warn}});
  }
  statistics["self_calibration"] = self;
  statistics["calibration_check"] = checks;
}

std::vector<std::string> UnregisteredNames(const SfmInput& input, const MapperModel& model) {
  std::vector<std::string> names;
  for (const FrameId f : model.unregistered) {
    names.push_back(input.images.at(input.frames.at(f).sensors[0].image_id).name);
  }
  return names;
}

// The mapper's models, largest first: all of them with --all-models, else the largest.
std::vector<Reconstruction> Map(const SfmInput& input, const SfmOptions& o,
                                const ToolContext& tool, SfmSummary& summary) {
  const Tracks tracks = BuildTracks(input);
  spdlog::info("sfm ({}): {} frames, {} images, {} verified pairs, {} tracks", summary.mode,
               input.frames.size(), input.images.size(), input.pairs.size(),
               tracks.elements.size());
  std::vector<MapperModel> found = RunMapper(input, tracks, o.mapper, tool.progress);
  summary.models = static_cast<int>(found.size());
  summary.intrinsics = found.front().intrinsics;
  summary.unregistered = UnregisteredNames(input, found.front());
  if (found.size() > 1) {
    spdlog::warn("sfm: the matches fall into {} separate models; sparse/ holds the largest "
                 "({} images){}", found.size(), found.front().model.images.size(),
                 o.all_models ? ", sparse/models/<n>/ the others" : " (--all-models writes all)");
  }
  std::vector<Reconstruction> models;
  for (std::size_t m = 0; m < found.size() && (m == 0 || o.all_models); ++m) {
    models.push_back(std::move(found[m].model));
  }
  return models;
}

// The image each point colour is read from: the colour-corrected copy where there is one.
std::map<ImageId, std::string> ColourSources(const Project& project) {
  std::map<ImageId, std::string> paths = project.VariantPaths("colour");
  for (const ImageRow& image : project.Db().ReadImages()) {
    paths.emplace(image.image_id, project.ImagePath(image));
  }
  return paths;
}

std::set<std::string> ImageNames(const Database& db) {
  std::set<std::string> names;
  for (const ImageRow& image : db.ReadImages()) names.insert(image.name);
  return names;
}

// Checks that sparse/ may be written (and replaced with --force); writes nothing.
std::string CheckSparseFolder(const SfmOptions& o, const Project& project, bool force) {
  const std::string sparse = (fs::path(project.Dir()) / "sparse").string();
  if (fs::exists(sparse) && !fs::is_empty(sparse) && !force) {
    throw BadInput(sparse + " is not empty (a model is there): use --force to replace it");
  }
  if (!o.import_colmap.empty() && fs::exists(o.import_colmap) && fs::exists(sparse)) {
    const fs::path from = fs::weakly_canonical(o.import_colmap), to = fs::canonical(sparse);
    if (std::mismatch(to.begin(), to.end(), from.begin(), from.end()).first == to.end()) {
      throw BadInput(o.import_colmap + " is inside " + sparse + ", which the import replaces: "
                     "move the COLMAP model out of it first");
    }
  }
  CheckDirectoryCanBeWritten(sparse);
  return sparse;
}

}  // namespace

std::string SfmInputsDigest(const SfmOptions& o, const Project& project) {
  const Database& db = project.Db();
  Digest digest;
  digest.Update(o.import_colmap.empty() ? ModeOf(o, project) : "imported");
  digest.Update(FeaturesDigest(db));
  digest.Update(StoredWorkKey(db, "match").value_or(""));  // the match run's options, inputs
  for (const std::int64_t pair : db.ReadTwoViewGeometryPairIds()) digest.Update(pair);
  if (!o.import_colmap.empty()) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(o.import_colmap, error)) {
      if (entry.is_regular_file()) digest.UpdateFileStamp(entry.path().string());
    }
  }
  if (o.colours) {  // the images the points' colours come from
    for (const auto& [id, path] : ColourSources(project)) digest.UpdateFileStamp(path);
  }
  if (!o.scale_bars.empty()) digest.Update("scale-bars").UpdateFile(o.scale_bars);
  return digest.Hex();
}

SfmSummary RunSfm(const SfmOptions& o, const ToolContext& tool) {
  Project project = Project::Open(tool.common.project);
  Database& db = project.Db();
  SfmSummary summary;
  RecoverKilledRuns(project.Dir());
  summary.sparse_dir = CheckSparseFolder(o, project, tool.common.force);
  summary.mode = o.import_colmap.empty() ? ModeOf(o, project) : "imported";
  // Every input is read and checked before the run is recorded or anything written.
  std::vector<Reconstruction> models;
  std::optional<SfmInput> input;
  if (!o.import_colmap.empty()) {
    models.push_back(Import(db, o.import_colmap));
    summary.models = 1;
  } else {
    CheckMatchesAreCurrent(db);
    input = ReadSfmInput(db, summary.mode == "stereo", o.correspondences);
    if (o.mapper.self_calibration.all) {
      for (const auto& [id, camera] : input->cameras) input->guessed.insert(id);
    }
    CheckInput(*input, db.Path());
    summary.input_frames = static_cast<int>(input->frames.size());
  }
  if (o.colours) CheckImagesFitTheirCameras(db, ColourSources(project));
  std::optional<ScaleBars> bars;
  if (!o.scale_bars.empty()) bars = ReadScaleBars(o.scale_bars, ImageNames(db));
  RecordStageRun(db, tool.run, SfmInputsDigest(o, project), [&](StageRunId) {
    if (input) models = Map(*input, o, tool, summary);
    if (bars) {
      summary.scale_fit = FitScaleBars(models.front(), *bars);
      LogScaleFit(*summary.scale_fit, bars->path);
      ScaleModel(summary.scale_fit->scale, &models.front());
    }
    if (o.colours) {
      const std::map<ImageId, std::string> paths = ColourSources(project);
      for (Reconstruction& model : models) ColourPoints(model, paths, tool.progress);
    }
    std::map<RigId, double> calibrated;
    for (const RigRow& rig : db.ReadRigs()) calibrated[rig.rig_id] = rig.baseline_m;
    summary.statistics = ComputeStatistics(models.front(), calibrated);
    nlohmann::json statistics = nlohmann::json::parse(StatisticsJson(summary.statistics));
    statistics["mode"] = summary.mode;
    statistics["input_frames"] = summary.input_frames;
    statistics["models"] = summary.models;
    statistics["unregistered"] = summary.unregistered;
    if (summary.scale_fit) {
      statistics["scale_bars"] = nlohmann::json::parse(ScaleFitJson(*summary.scale_fit, bars->path));
    }
    AddIntrinsicsReport(summary.intrinsics, statistics);
    WriteModels(project.Dir(), models, statistics.dump(2, ' ', false, nlohmann::json::error_handler_t::replace));
    const ModelStatistics& st = summary.statistics;
    return fmt::format("{} images, {} frames of {}, {} points, mean track length {:.2f}, mean "
                       "reprojection error {:.3f} px", st.images, st.frames, summary.input_frames,
                       st.points, st.mean_track_length, st.mean_reprojection_px) +
           (summary.scale_fit ? fmt::format(", scaled by {:.6f} from {} scale bar(s)",
                                            summary.scale_fit->scale, summary.scale_fit->bars_used)
                              : "");
  });
  return summary;
}

}  // namespace benthic
