#include "stages.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "subprocess.h"

namespace benthic::run_detail {
namespace fs = std::filesystem;

std::string StageExecutable(const std::string& tools_dir, const std::string& stage) {
  return (fs::path(tools_dir) / ("benthic-" + stage)).string();
}

namespace {

void AddEach(std::vector<std::string>& args, const char* flag,
             const std::vector<std::string>& values) {
  for (const std::string& v : values) args.insert(args.end(), {flag, v});
}

std::vector<std::string> EvalArguments(const RunOptions& options, const CommonOptions& common) {
  const fs::path project(common.project);
  return {"--model", FinalProduct(common.project), "--gt", options.gt,
          "--out", (project / "eval").string(), "--init", "poses",
          "--model-poses", (project / "sparse" / "images.txt").string(),
          "--label", fs::absolute(project).lexically_normal().filename().string()};
}

}  // namespace

std::vector<std::string> StageArguments(const std::string& stage, const RunOptions& options,
                                        const CommonOptions& common) {
  std::vector<std::string> args;
  if (stage == "eval") {
    args = EvalArguments(options, common);
  } else {
    args = {"--project", common.project};
  }
  if (!common.config.empty()) args.insert(args.end(), {"--config", common.config});
  if (common.threads > 0) args.insert(args.end(), {"--threads", std::to_string(common.threads)});
  args.insert(args.end(), {"--log-level", common.log_level, "--progress", "jsonl"});
  if (stage == "init") {
    AddEach(args, "--left", options.left);
    AddEach(args, "--right", options.right);
    AddEach(args, "--images", options.images);
    AddEach(args, "--calibration", options.calibration);
  }
  return args;
}

std::string FinalProduct(const std::string& project) {
  for (const char* product : {"texture/mesh.obj", "mesh/mesh.ply", "dense/fused.ply"}) {
    const fs::path path = fs::path(project) / product;
    if (fs::is_regular_file(path)) return path.string();
  }
  return (fs::path(project) / "sparse" / "points3D.txt").string();
}

std::string EvalRecordPath(const std::string& project) {
  return (fs::path(project) / "eval" / "benthic-run.key").string();
}

std::string EvalKey(const std::vector<std::string>& arguments, const RunOptions& options,
                    const CommonOptions& common) {
  Digest digest;
  for (const std::string& a : arguments) digest.Update(a).Update(std::string_view("\0", 1));
  if (!common.config.empty()) digest.UpdateFile(common.config);
  digest.UpdateFileStamp(FinalProduct(common.project));
  digest.UpdateFileStamp(options.gt);
  return digest.Hex();
}

StatusAnswer AskStatus(const std::string& executable, const std::string& stage,
                       const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{executable};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const bool keeps_no_record = stage == "eval" || stage == "report";
  argv.push_back(keeps_no_record ? "--dump-config" : "--status");
  std::string out;
  std::string last_error;
  const ProcessResult result = RunProcess(
      argv, [&](const std::string& line) { out += line + "\n"; },
      [&](const std::string& line) {
        if (!line.empty()) last_error = line;
      });
  if (!result.started) throw BadInput(executable + " cannot be executed");
  if (result.exit_code == kExitBadInput) return {{}, last_error};
  if (result.exit_code != 0) {
    throw std::runtime_error(executable + " --status failed (exit " +
                             std::to_string(result.exit_code) + "): " + last_error);
  }
  if (keeps_no_record) return {};  // its options are good; EvalStatus says the rest
  try {
    const nlohmann::json j = nlohmann::json::parse(out);
    return {{j.at("up_to_date").get<bool>(), j.at("resumable").get<bool>(),
             j.at("reason").get<std::string>()},
            ""};
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(executable + " --status printed no status: " + out);
  }
}

}  // namespace benthic::run_detail

namespace benthic::run_detail {

StageStatus EvalStatus(const std::string& project, const std::string& key) {
  std::ifstream in(EvalRecordPath(project));
  std::string recorded;
  if (!(in >> recorded)) return {false, false, "it has not run in this project"};
  if (recorded != key) return {false, false, "its model, ground truth or options changed"};
  if (!fs::is_regular_file(fs::path(project) / "eval" / "metrics.json")) {
    return {false, false, "its output is missing: eval/metrics.json"};
  }
  return {true, false, "up to date (" + EvalRecordPath(project) + ")"};
}

}  // namespace benthic::run_detail
