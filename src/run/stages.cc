#include "stages.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "benthic/colour/colour.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/eval/eval.h"
#include "benthic/features/features.h"
#include "benthic/init/init.h"
#include "benthic/matching/matching.h"
#include "benthic/mesh/mesh.h"
#include "benthic/mvs/mvs.h"
#include "benthic/sfm/sfm.h"
#include "benthic/texture/texture.h"
#include "benthic/run/process.h"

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

// The gamma benthic-texture encoded its texture with (its report.json's options), for eval's
// --model-gamma; 1 when the model is not the texture or the report says nothing.
double ModelGamma(const std::string& project, const std::string& model) {
  if (fs::path(model).filename() != "mesh.obj") return 1;
  std::ifstream in(fs::path(project) / "texture" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!report.is_object() || !report.contains("options") || !report.at("options").is_object()) {
    return 1;
  }
  const nlohmann::json& options = report.at("options");
  const auto gamma = options.find("gamma");
  return gamma != options.end() && gamma->is_number() ? gamma->get<double>() : 1;
}

// eval of the furthest product; a texture's colours decoded with the gamma it was encoded with.
std::vector<std::string> EvalArguments(const RunOptions& options, const CommonOptions& common) {
  const fs::path project(common.project);
  const std::string model = FinalProduct(common.project, options.until);
  return {"--model", model, "--gt", options.gt,
          "--out", (project / "eval").string(), "--init", "poses",
          "--model-poses", (project / "sparse" / "images.txt").string(),
          "--model-gamma", fmt::format("{}", ModelGamma(common.project, model)),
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

std::string FinalProduct(const std::string& project, const std::string& until) {
  struct Product {
    const char* stage;
    const char* file;
  };
  static constexpr Product kProducts[] = {
      {"texture", "texture/mesh.obj"}, {"mesh", "mesh/mesh.ply"}, {"mvs", "dense/fused.ply"}};
  const std::vector<std::string>& stages = PipelineStageNames();
  const auto index = [&](const std::string& s) {
    return std::find(stages.begin(), stages.end(), s) - stages.begin();
  };
  const bool all = until == "auto" || until == "eval";
  for (const Product& product : kProducts) {
    if (!all && index(product.stage) > index(until)) continue;
    const fs::path path = fs::path(project) / product.file;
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
  digest.UpdateFileStamp(FinalProduct(common.project, options.until));
  digest.UpdateFileStamp(options.gt);
  return digest.Hex();
}

namespace {

// One stage's --status, in this process: its options parsed and checked as its tool would.
template <typename Options>
StageStatus StatusIn(const std::vector<std::string>& arguments,
                     ToolInfo (*describe)(const Options&)) {
  Options options;
  const ToolInfo info = describe(options);
  return StatusOfArguments(arguments, info, options);
}

StageStatus StatusOfStage(const std::string& stage, const std::vector<std::string>& args) {
  if (stage == "init") return StatusIn<InitOptions>(args, InitToolInfo);
  if (stage == "colour") return StatusIn<ColourOptions>(args, ColourToolInfo);
  if (stage == "features") return StatusIn<FeaturesOptions>(args, FeaturesToolInfo);
  if (stage == "match") return StatusIn<MatchOptions>(args, MatchToolInfo);
  if (stage == "sfm") return StatusIn<SfmOptions>(args, SfmToolInfo);
  if (stage == "mvs") return StatusIn<MvsOptions>(args, MvsToolInfo);
  if (stage == "mesh") return StatusIn<MeshOptions>(args, MeshToolInfo);
  if (stage == "texture") return StatusIn<TextureOptions>(args, TextureToolInfo);
  if (stage == "eval") return StatusIn<EvalOptions>(args, EvalToolInfo);
  throw InternalError("benthic-run cannot ask stage '" + stage + "' its status");
}

}  // namespace

StatusAnswer AskStatus(const std::string& stage, const std::vector<std::string>& arguments) {
  try {
    return {StatusOfStage(stage, arguments), ""};
  } catch (const BadInput& e) {
    return {{}, e.what()};
  }
}

}  // namespace benthic::run_detail

namespace benthic::run_detail {

std::string OptionsErrorOf(const std::string& executable,
                           const std::vector<std::string>& arguments) {
  std::vector<std::string> argv{executable};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  argv.push_back("--dump-config");
  std::string last_error;
  const ProcessResult result = RunProcess(
      argv, [](const std::string&) {},
      [&](const std::string& line) {
        if (!line.empty()) last_error = line;
      });
  if (!result.started) throw BadInput(executable + " cannot be executed");
  if (result.exit_code == kExitBadInput) return last_error;
  if (result.exit_code != 0) {
    throw std::runtime_error(executable + " --dump-config failed (exit " +
                             std::to_string(result.exit_code) + "): " + last_error);
  }
  return "";
}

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
