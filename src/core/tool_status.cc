// --status: whether a stage's latest successful run still stands (core/tool.h).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "benthic/core/error.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/core/tool.h"
#include "benthic/core/version.h"

namespace benthic {
namespace {

// Why `last` does not stand for a run with these options and inputs (IsUpToDate said so).
std::string Difference(const StageRunRow& last, const std::string& digest) {
  if (last.benthic_version != kVersion) {
    return "the last run was benthic " + last.benthic_version + ", this is " + kVersion;
  }
  if (last.inputs_digest != digest) return "its inputs changed since the last run";
  return "its options differ from the last run's";
}

}  // namespace

StageStatus StatusOf(const ToolInfo& info, const std::string& project_dir,
                     const std::string& options_json) {
  if (!info.inputs_digest) return {false, false, "this tool keeps no record of its runs"};
  if (!ProjectExists(project_dir)) {
    return {false, false, "there is no project in " + project_dir};
  }
  const Project project = Project::Open(project_dir);
  std::optional<StageRunRow> last_success;
  std::optional<StageRunRow> latest;
  for (StageRunRow& row : project.Db().ReadStageRuns()) {
    if (row.stage != info.stage) continue;
    if (row.outcome == "success") last_success = row;
    latest = std::move(row);
  }
  std::string digest;
  try {
    digest = info.inputs_digest(project);
  } catch (const BadInput& e) {
    return {false, false, std::string("its inputs are not ready: ") + e.what()};
  }
  const bool resumable = latest && latest->outcome != "success" &&
                         SameWork(*latest, options_json, digest, {});
  if (!last_success) {
    return {false, resumable,
            resumable ? "its last run (" + std::to_string(latest->run_id.value) +
                            ") stopped before the end and resumes"
                      : "it has not run successfully in this project"};
  }
  if (!IsUpToDate(*last_success, options_json, digest)) {
    return {false, resumable, Difference(*last_success, digest)};
  }
  if (info.missing_output) {
    const std::string missing = info.missing_output(project);
    if (!missing.empty()) return {false, false, "its output is missing: " + missing};
  }
  return {true, false, "up to date (run " + std::to_string(last_success->run_id.value) + ", " +
                           last_success->started_at + ")"};
}

std::string FirstMissingFile(const Project& project, const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    const std::filesystem::path path = std::filesystem::path(project.Dir()) / file;
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) return path.string();
  }
  return "";
}

std::string StageStatusJson(const std::string& stage, const StageStatus& status) {
  return nlohmann::json{{"stage", stage}, {"up_to_date", status.up_to_date},
                        {"resumable", status.resumable}, {"reason", status.reason}}
      .dump();
}

}  // namespace benthic
