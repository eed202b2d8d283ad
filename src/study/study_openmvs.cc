// The OpenMVS row: its CPU pipeline (InterfaceCOLMAP, DensifyPointCloud, ReconstructMesh) on
// the COLMAP row's undistorted workspace, then benthic-eval of its mesh (study_detail.h).
// OpenMVS is not a Debian package: it runs only when BENTHIC_PEERS names a folder with its
// programs in bin/.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "benthic/core/digest.h"
#include "benthic/core/logging.h"
#include "benthic/core/version.h"
#include "benthic/run/process.h"
#include "study_detail.h"

namespace benthic::study_detail {
namespace {
namespace fs = std::filesystem;

constexpr const char* kPrograms[] = {"InterfaceCOLMAP", "DensifyPointCloud", "ReconstructMesh"};

// BENTHIC_PEERS/bin when it holds every program, else "" and `why` says what is missing.
std::string PeerBin(std::string& why) {
  const char* peers = std::getenv("BENTHIC_PEERS");
  if (!peers || !*peers) {
    why = "OpenMVS is not a Debian package: set BENTHIC_PEERS to a folder with its programs in "
          "bin/ to run it";
    return "";
  }
  const fs::path bin = fs::path(peers) / "bin";
  for (const char* program : kPrograms) {
    if (::access((bin / program).c_str(), X_OK) != 0) {
      why = (bin / program).string() + " is missing (BENTHIC_PEERS=" + peers + ")";
      return "";
    }
  }
  return bin.string();
}

// The eval of OpenMVS's mesh: the study's settings, the scale free (COLMAP's model has none),
// the coarse alignment from the COLMAP row's cameras (OpenMVS keeps COLMAP's frame).
std::vector<std::string> EvalCommand(const Study& study, const std::string& mesh,
                                     const std::string& colmap_project, const std::string& gt,
                                     const std::string& out, const std::string& label) {
  const StudyEvaluation& e = study.evaluation;
  return {ExecutableDir() + "/benthic-eval", "--model", mesh, "--gt", gt, "--out", out,
          "--init", "poses", "--model-poses", (fs::path(colmap_project) / "sparse" / "images.txt").string(),
          "--scale", "free", "--crop", e.crop, "--clip", fmt::format("{}", e.clip), "--bins",
          std::to_string(e.bins), "--thresholds", e.thresholds, "--heatmap-view", "gt",
          "--label", label, "--force", "--progress", "none"};
}

}  // namespace

StudyRow RunOpenMvsRow(const Study& study, const StudySystem&, const SurveyFiles& survey,
                       const StudyRow& colmap_row, StudyRow row, const ToolContext& context) {
  std::string why;
  const std::string bin = PeerBin(why);
  row.outcome = "not run";
  if (bin.empty()) {
    row.reason = why;
    return row;
  }
  if (colmap_row.metrics.empty()) {
    row.reason = "it works on the COLMAP row's workspace, and this survey has no COLMAP row that "
                 "worked";
    return row;
  }
  // Absolute: OpenMVS reads a relative path against its working folder (-w), not ours.
  const fs::path work = fs::absolute(fs::path(study.out) / "peers" / Slug(row.name));
  const fs::path dense = fs::absolute(fs::path(colmap_row.project) / "dense");
  const std::string log = (work / "openmvs.log").string();
  const std::string threads = std::to_string(context.common.threads);
  const std::vector<std::vector<std::string>> commands = {
      {bin + "/InterfaceCOLMAP", "-i", dense.string(), "-o", (work / "scene.mvs").string(),
       "--image-folder", (dense / "images").string(), "-w", work.string()},
      {bin + "/DensifyPointCloud", (work / "scene.mvs").string(), "-w", work.string(),
       "--max-threads", threads},
      {bin + "/ReconstructMesh", (work / "scene_dense.mvs").string(), "-w", work.string(),
       "--max-threads", threads},
      EvalCommand(study, (work / "scene_dense_mesh.ply").string(), colmap_row.project, survey.gt,
                  (work / "eval").string(), row.name)};
  fs::create_directories(work);
  // The commands and the stamps of the workspace they read: the row is reused while they hold.
  Digest key;
  key.Update(kVersion);
  for (const auto& command : commands) {
    for (const std::string& a : command) key.Update(a);
  }
  for (const char* file : {"sparse/cameras.txt", "sparse/images.txt", "sparse/points3D.txt"}) {
    key.UpdateFileStamp((dense / file).string());
  }
  key.UpdateFileStamp(survey.gt);
  const std::string key_path = (work / "openmvs.key").string();
  row.metrics = (work / "eval" / "metrics.json").string();
  row.heatmap = (work / "eval" / "heatmap.png").string();
  if (!context.common.force && ReadText(key_path) == key.Hex() && fs::is_regular_file(row.metrics)) {
    row.outcome = "up to date";
    return row;
  }
  fs::remove(key_path);
  const auto start = std::chrono::steady_clock::now();
  for (const auto& command : commands) {
    spdlog::info("study: {}", fs::path(command.front()).filename().string());
    const ProgramResult r = RunLogged(command, log);
    if (r.exit_code != 0) {
      row.metrics.clear();
      row.heatmap.clear();
      row.outcome = "failed";
      row.reason = fs::path(command.front()).filename().string() + " failed (exit " +
                   std::to_string(r.exit_code) + "): " + r.last_error + "; its log is " + log;
      return row;
    }
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.outcome = "ok";
  WriteIfChanged(key_path, key.Hex());
  return row;
}

}  // namespace benthic::study_detail
