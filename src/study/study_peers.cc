// The peers' rows: COLMAP's sparse reconstruction under benthic's dense stages, and OpenMVS's
// CPU pipeline on its workspace (study_detail.h).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "benthic/core/database.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project_lock.h"
#include "benthic/core/version.h"
#include "benthic/model/colmap_model.h"
#include "benthic/run/process.h"
#include "benthic/run/run.h"
#include "study_detail.h"

namespace benthic::study_detail {
namespace fs = std::filesystem;

ProgramResult RunLogged(const std::vector<std::string>& argv, const std::string& log_path) {
  fs::create_directories(fs::path(log_path).parent_path());
  std::ofstream log(log_path, std::ios::app);
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  log << "== " << UtcNowIso8601() << " " << command << "\n" << std::flush;
  ProgramResult result;
  std::string last_line;
  const auto keep = [&](const std::string& line) {
    log << line << "\n";
    if (line.empty()) return;
    last_line = line;
    if (line.find("error") != std::string::npos || line.find("ERROR") != std::string::npos) {
      result.last_error = line;
    }
  };
  const ProcessResult p = RunProcess(argv, keep, keep);
  result.exit_code = p.started ? p.exit_code : 127;
  if (!p.started) result.last_error = argv.front() + " could not be executed";
  if (result.exit_code > 128) result.last_error = "killed by signal " + std::to_string(result.exit_code - 128);
  if (result.last_error.empty()) result.last_error = last_line;
  log << "== exit " << result.exit_code << "\n" << std::flush;
  return result;
}

std::string OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::string ColmapVersion(const std::string& colmap) {
  std::string first;
  RunProcess({colmap, "-h"}, [&](const std::string& l) { if (first.empty()) first = l; },
             [](const std::string&) {});
  return first;
}

namespace {

struct ColmapPlan {
  std::vector<std::vector<std::string>> commands;
  std::string key;  // the version and the commands: the COLMAP half is redone when it changes
};

// COLMAP's three commands on the project's images (listed, so that nothing else under the
// image root is read) with the project's calibration as its starting camera, which its
// mapper refines (its defaults: focal length and distortion).
ColmapPlan PlanColmap(const std::string& colmap, const std::string& project,
                      const std::string& work, int threads) {
  const Database db = Database::Open((fs::path(project) / "database.db").string());
  const std::vector<CameraRow> cameras = db.ReadCameras();
  if (cameras.empty()) throw BadInput(project + ": the project has no camera");
  std::string params;
  for (double p : cameras.front().params) params += (params.empty() ? "" : ",") + fmt::format("{}", p);
  std::string list;
  for (const ImageRow& image : db.ReadImages()) list += image.name + "\n";
  const std::string list_path = (fs::path(work) / "images.txt").string();
  WriteIfChanged(list_path, list);
  const std::string root = db.Meta("image_root").value_or("");
  const std::string database = (fs::path(work) / "database.db").string();
  const std::string n = std::to_string(threads > 0 ? threads : -1);
  ColmapPlan plan;
  plan.commands = {
      {colmap, "feature_extractor", "--database_path", database, "--image_path", root,
       "--image_list_path", list_path, "--ImageReader.single_camera", "1",
       "--ImageReader.camera_model", ColmapCameraModelName(cameras.front().model_id),
       "--ImageReader.camera_params", params, "--SiftExtraction.use_gpu", "0",
       "--SiftExtraction.num_threads", n},
      {colmap, "sequential_matcher", "--database_path", database, "--SiftMatching.use_gpu", "0",
       "--SiftMatching.num_threads", n, "--SequentialMatching.overlap", "10"},
      {colmap, "mapper", "--database_path", database, "--image_path", root, "--image_list_path",
       list_path, "--output_path", (fs::path(work) / "models").string(), "--Mapper.num_threads",
       n}};
  // The images' stamps too: a survey rendered again (another seed, another water) keeps its
  // names, and COLMAP's model of the old images must not be reused on the new ones.
  Digest images;
  for (const ImageRow& image : db.ReadImages()) images.UpdateFileStamp((fs::path(root) / image.name).string());
  plan.key = ColmapVersion(colmap) + "\n" + list + images.Hex() + "\n";
  for (const auto& c : plan.commands) {
    for (const std::string& a : c) plan.key += a + " ";
    plan.key += "\n";
  }
  return plan;
}

// The largest of the mapper's models (most registered images), written as text to `model`.
std::string KeepLargestModel(const std::string& work, const std::string& model) {
  std::optional<Reconstruction> best;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(work) / "models", ec)) {
    if (!entry.is_directory()) continue;
    Reconstruction r = ReadColmapModel(entry.path().string());
    if (!best || r.images.size() > best->images.size()) best = std::move(r);
  }
  if (!best || best->images.empty()) return "colmap mapper made no model";
  fs::remove_all(model);
  fs::create_directories(model);
  WriteColmapTextModel(model, *best);
  spdlog::info("study: colmap registered {} images, {} points", best->images.size(),
               best->points.size());
  return "";
}

// "colmap registered N of M images": the model's images against the list COLMAP was given.
std::string ColmapRegistered(const std::string& work, const std::string& model) {
  std::size_t listed = 0;
  for (const char c : ReadText((fs::path(work) / "images.txt").string())) listed += c == '\n';
  const std::size_t registered =
      ReadColmapImagesText((fs::path(model) / "images.txt").string(), ColmapPoints2D::kSkip).size();
  return fmt::format("colmap registered {} of {} images", registered, listed);
}

// COLMAP's half of the row, unless the model in `model` was made by the same commands.
std::string RunColmap(const std::string& colmap, const std::string& project,
                      const std::string& work, const std::string& model,
                      const ToolContext& context) {
  fs::create_directories(work);
  const ColmapPlan plan = PlanColmap(colmap, project, work, context.common.threads);
  const std::string key_path = (fs::path(work) / "colmap.key").string();
  if (!context.common.force && ReadText(key_path) == plan.key &&
      fs::is_regular_file(fs::path(model) / "images.txt")) {
    spdlog::info("study: COLMAP's model is up to date ({})", model);
    return "";
  }
  fs::remove(key_path);
  fs::remove(fs::path(work) / "database.db");
  fs::remove_all(fs::path(work) / "models");
  fs::create_directories(fs::path(work) / "models");
  for (const auto& command : plan.commands) {
    spdlog::info("study: colmap {}", command[1]);
    const ProgramResult r = RunLogged(command, (fs::path(work) / "colmap.log").string());
    if (r.exit_code != 0) {
      return "colmap " + command[1] + " failed (exit " + std::to_string(r.exit_code) + "): " +
             r.last_error + "; its log is " + (fs::path(work) / "colmap.log").string();
    }
  }
  const std::string error = KeepLargestModel(work, model);
  if (error.empty()) WriteIfChanged(key_path, plan.key);
  return error;
}

}  // namespace

StudyRow RunColmapRow(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                      StudyRow row, const ToolContext& context) {
  const std::string colmap = OnPath("colmap");
  if (colmap.empty()) {
    row.outcome = "not run";
    row.reason = "colmap is not installed (tools/setup.sh installs Debian's colmap)";
    return row;
  }
  const std::string slug = Slug(row.name);
  row.project = (fs::path(study.out) / "runs" / slug).string();
  const fs::path work = fs::path(study.out) / "peers" / slug;
  const std::string model = fs::absolute(work / "sparse").lexically_normal().string();
  const ProjectLock lock(row.project, "benthic-run study", true, kRunLockFileName);
  row.outcome = "up to date";
  if (!RunImportPipeline(study, system, survey, model, false, row, context)) return row;
  const auto start = std::chrono::steady_clock::now();
  const std::string error = RunColmap(colmap, row.project, work.string(), model, context);
  row.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!error.empty()) {
    row.outcome = "failed";
    row.reason = error;
    return row;
  }
  RunImportPipeline(study, system, survey, model, true, row, context);
  // A row that fails after COLMAP's half (eval finding no overlap with a model of a few
  // images) says how much of the survey COLMAP registered, which is the cause.
  if (row.outcome == "failed") {
    row.reason = ColmapRegistered(work.string(), model) + "; " + row.reason;
  }
  return row;
}

}  // namespace benthic::study_detail
