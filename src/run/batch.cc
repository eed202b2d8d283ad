// Batches of dives: the batch file, the runs in turn, the summary table (run/run.h).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "benthic/core/error.h"
#include "benthic/run/yaml_file.h"
#include "benthic/core/logging.h"
#include "benthic/core/project_lock.h"
#include "benthic/geometry/ply.h"
#include "benthic/run/run.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;

using yaml_file::At;
using yaml_file::Resolve;
using yaml_file::Scalar;

BatchDive ReadDive(const std::string& path, const YAML::Node& node) {
  if (!node.IsMap()) throw BadInput(At(path, node) + ": a dive must be a mapping of keys");
  BatchDive dive;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const std::string value = Scalar(path, item.first, item.second);
    if (key == "name") dive.name = value;
    else if (key == "project") dive.project = Resolve(path, value);
    else if (key == "left") dive.run.left = {Resolve(path, value)};
    else if (key == "right") dive.run.right = {Resolve(path, value)};
    else if (key == "images") dive.run.images = {Resolve(path, value)};
    else if (key == "calibration") dive.run.calibration = {Resolve(path, value)};
    else if (key == "gt") dive.run.gt = Resolve(path, value);
    else {
      throw BadInput(At(path, item.first) + ": unknown key '" + key +
                     "' in a dive (name, project, left, right, images, calibration, gt)");
    }
  }
  if (dive.project.empty()) throw BadInput(At(path, node) + ": a dive needs a 'project'");
  if (dive.name.empty()) dive.name = fs::path(dive.project).filename().string();
  try {
    dive.run.Check();
  } catch (const BadInput& e) {
    throw BadInput(At(path, node) + ": dive " + dive.name + ": " + e.what());
  }
  return dive;
}

}  // namespace

Batch ReadBatch(const std::string& path) {
  const YAML::Node root = yaml_file::Load(path, "the batch file");
  if (!root.IsMap()) throw BadInput(path + ": a batch file must be a mapping with a 'dives' list");
  Batch batch;
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (key == "config") {
      batch.config = Resolve(path, Scalar(path, item.first, item.second));
    } else if (key == "dives") {
      if (!item.second.IsSequence()) throw BadInput(At(path, item.second) + ": 'dives' must be a list");
      for (const auto& dive : item.second) batch.dives.push_back(ReadDive(path, dive));
    } else {
      throw BadInput(At(path, item.first) + ": unknown key '" + key + "' (config, dives)");
    }
  }
  if (batch.dives.empty()) throw BadInput(path + ": the batch has no dives");
  std::set<std::string> projects;
  for (const BatchDive& d : batch.dives) {
    if (!projects.insert(fs::absolute(d.project).lexically_normal().string()).second) {
      throw BadInput(path + ": two dives share the project " + d.project);
    }
  }
  return batch;
}

namespace {

long long PlyCount(const fs::path& path, const char* element) {
  if (!fs::is_regular_file(path)) return -1;
  try {
    const PlyData header = ReadPlyHeader(path.string());
    const PlyElement* e = header.Find(element);
    return e ? static_cast<long long>(e->count) : -1;
  } catch (const BadInput&) {
    return -1;
  }
}

void ReadProducts(DiveResult& r) {
  const fs::path project(r.project);
  std::ifstream in(project / "sparse" / "statistics.json");
  const nlohmann::json stats = nlohmann::json::parse(in, nullptr, false);
  if (stats.is_object()) {
    const long long frames = stats.value("frames", 0LL);
    r.registered = frames > 0 ? frames : stats.value("images", -1LL);
    r.sparse_points = stats.value("points", -1LL);
  }
  r.dense_points = PlyCount(project / "dense" / "fused.ply", "vertex");
  r.faces = PlyCount(project / "mesh" / "mesh.ply", "face");
}

}  // namespace

std::vector<DiveResult> RunBatch(const Batch& batch, const BatchOptions& options,
                                 const ToolContext& context) {
  std::vector<DiveResult> results;
  for (std::size_t i = 0; i < batch.dives.size(); ++i) {
    const BatchDive& dive = batch.dives[i];
    spdlog::info("batch: dive {} of {}: {} ({})", i + 1, batch.dives.size(), dive.name,
                 dive.project);
    CommonOptions common = context.common;
    common.project = dive.project;
    if (common.config.empty()) common.config = batch.config;
    ToolContext dive_context{common, context.progress, context.run};
    DiveResult r;
    r.name = dive.name;
    r.project = dive.project;
    RunOptions run = dive.run;
    run.from = options.from;
    run.until = options.until;
    try {
      run.Check();
      // The dive's run lock, as benthic-run takes it (its stages take the project's in turn).
      const ProjectLock lock(dive.project, "benthic-run batch", true, kRunLockFileName);
      r.run = RunPipeline(run, dive_context);
      r.ok = r.run.ok;
      for (const StageOutcome& o : r.run.stages) {
        if (o.outcome == "failed" || o.outcome == "bad-input") r.message = o.stage + ": " + o.reason;
      }
    } catch (const std::exception& e) {  // the dive's inputs or options: the next dive goes on
      r.message = e.what();
    }
    if (!r.ok) spdlog::error("batch: dive {} failed: {}", dive.name, r.message);
    ReadProducts(r);
    results.push_back(std::move(r));
  }
  return results;
}

std::string BatchTable(const std::vector<DiveResult>& results) {
  const auto count = [](long long v) { return v < 0 ? std::string("-") : std::to_string(v); };
  std::string table = "| dive | outcome | registered | points | dense points | faces |";
  for (const std::string& s : PipelineStageNames()) table += " " + s + " [s] |";
  table += " message |\n|---|---|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < PipelineStageNames().size(); ++i) table += "---:|";
  table += "---|\n";
  for (const DiveResult& r : results) {
    table += "| " + r.name + " | " + (r.ok ? "ok" : "FAILED") + " | " + count(r.registered) +
             " | " + count(r.sparse_points) + " | " + count(r.dense_points) + " | " +
             count(r.faces) + " |";
    for (const std::string& s : PipelineStageNames()) {
      std::string cell = " ";
      for (const StageOutcome& o : r.run.stages) {
        if (o.stage != s) continue;
        cell = o.outcome == "skipped" ? "up to date"
               : o.outcome == "not-run" ? "-"
                                        : fmt::format("{:.1f}", o.seconds);
      }
      table += " " + cell + " |";
    }
    std::string message = r.message;
    for (char& c : message) {
      if (c == '|' || c == '\n') c = c == '|' ? '/' : ' ';
    }
    table += " " + message + " |\n";
  }
  return table;
}

}  // namespace benthic
