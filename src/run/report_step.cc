// The survey report at the end of a run, and benthic-run report: benthic-report as a process,
// skipped when nothing it reads changed (run/run.h).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project.h"
#include "benthic/core/version.h"
#include "benthic/run/run.h"
#include "stages.h"
#include "benthic/run/process.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;
using namespace run_detail;

// What benthic-report reads, relative to the project (docs/run.md, the report's sections).
// The original and colour-corrected images it makes thumbnails of are the database's: a change
// to them reruns init or colour, which changes the database.
constexpr const char* kReportInputs[] = {
    "database.db",          "sparse/cameras.txt",        "sparse/images.txt",
    "sparse/points3D.txt",  "sparse/rig.txt",            "sparse/statistics.json",
    "dense/fused.ply",      "dense/fused.ply.vis",       "mesh/mesh.ply",
    "texture/mesh.obj",     "texture/mesh-colours.ply",  "eval/metrics.json",
    "eval/table.md",        "eval/histogram.svg",        "eval/heatmap.png",
    "report/index.html"};

std::string ReportKey(const CommonOptions& common) {
  const fs::path project(common.project);
  Digest digest;
  digest.Update(std::string_view(kVersion));
  for (const char* input : kReportInputs) digest.UpdateFileStamp((project / input).string());
  const std::string summary = RunSummaryPath(common.project);
  if (fs::is_regular_file(summary)) digest.UpdateFile(summary);
  if (!common.config.empty()) digest.UpdateFile(common.config);
  return digest.Hex();
}

std::string KeyPath(const std::string& project) {
  return (fs::path(project) / "report" / "benthic-run.key").string();
}

bool KeyMatches(const std::string& project, const std::string& key) {
  std::ifstream in(KeyPath(project));
  std::string recorded;
  return (in >> recorded) && recorded == key &&
         fs::is_regular_file(fs::path(project) / "report" / "index.html");
}

std::string ReportExecutable() {
  const std::string executable = StageExecutable(ExecutableDir(), "report");
  if (!fs::is_regular_file(executable)) {
    throw BadInput("benthic-report is not installed beside benthic-run (" + executable +
                   "); build it");
  }
  return executable;
}

}  // namespace

namespace run_detail {

void CheckReport(const CommonOptions& common) {
  const std::string executable = ReportExecutable();
  if (common.config.empty()) return;
  bool has_section = false;
  try {
    has_section = YAML::LoadFile(common.config)["report"].IsDefined();
  } catch (const YAML::Exception&) {
    return;  // the stages' own checks name the file and what is wrong with it
  }
  if (!has_section) return;
  const std::string error =
      OptionsErrorOf(executable, StageArguments("report", RunOptions{}, common));
  if (!error.empty()) {
    throw BadInput("benthic-report refuses its options, so nothing was run: " + error);
  }
}

}  // namespace run_detail

StageOutcome WriteProjectReport(const ToolContext& context, bool force) {
  const std::string& project = context.common.project;
  const std::string executable = ReportExecutable();
  if (!ProjectExists(project)) throw BadInput("there is no project in " + project);
  const std::string page = (fs::absolute(project) / "report" / "index.html").lexically_normal();
  // The key is taken before the report is written (index.html's stamp is one of its inputs,
  // so a page changed or removed by hand is written again) and recorded with the new page's.
  if (!force && KeyMatches(project, ReportKey(context.common))) {
    spdlog::info("run: report skipped: up to date ({})", page);
    return {"report", "skipped", "up to date", 0};
  }
  fs::create_directories(fs::path(project) / "logs");
  const StageResult result =
      RunStage("report", executable, StageArguments("report", RunOptions{}, context.common),
               project, context.progress);
  if (result.exit_code != 0) {
    spdlog::error("run: the report failed (exit {}): {}; its log is {}", result.exit_code,
                  result.last_error, result.log_path);
    return {"report", result.exit_code == kExitBadInput ? "bad-input" : "failed",
            result.last_error, result.seconds};
  }
  WriteFileAtomic(KeyPath(project), ReportKey(context.common) + "\n");
  spdlog::info("run: the report is {}", page);
  return {"report", "success", page, result.seconds};
}

}  // namespace benthic
