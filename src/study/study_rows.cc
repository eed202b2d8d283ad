// The surveys, the rows' configs and the rows of benthic's pipeline (study_detail.h).
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project_lock.h"
#include "benthic/core/version.h"
#include "benthic/run/process.h"
#include "benthic/run/run.h"
#include "study_detail.h"

namespace benthic::study_detail {
namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteIfChanged(const std::string& path, const std::string& text) {
  if (fs::is_regular_file(path) && ReadText(path) == text) return;
  fs::create_directories(fs::path(path).parent_path());
  WriteFileAtomic(path, text);
}

namespace {

// benthic-synth's arguments for a survey, without --force and the display options.
std::vector<std::string> SynthArguments(const Study& study, const StudySurvey& survey,
                                        const std::string& dir) {
  std::vector<std::string> args = {"--out", dir, "--scale", fmt::format("{}", study.scale),
                                   "--frames", std::to_string(study.frames)};
  for (const auto& [key, value] : survey.synth) args.insert(args.end(), {"--" + key, value});
  return args;
}

SurveyFiles FilesOf(const std::string& dir) {
  const fs::path d(dir);
  SurveyFiles f{(d / "left").string(), (d / "right").string(), (d / "calibration.yaml").string(),
                (d / "gt" / "true_calibration.yaml").string(), (d / "gt" / "mesh.ply").string(),
                "", ""};
  if (fs::is_regular_file(d / "scale_bars.yaml")) f.scale_bars = (d / "scale_bars.yaml").string();
  return f;
}

}  // namespace

void CheckSurveyOptions(const Study& study) {
  for (const StudySurvey& survey : study.surveys) {
    if (!survey.IsSynthetic()) continue;
    std::vector<std::string> argv = {ExecutableDir() + "/benthic-synth"};
    const std::vector<std::string> args =
        SynthArguments(study, survey, (fs::path(study.out) / "surveys" / Slug(survey.name)).string());
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--force", "--dump-config"});
    std::string error;
    const ProcessResult r = RunProcess(argv, [](const std::string&) {},
                                       [&](const std::string& line) { if (!line.empty()) error = line; });
    if (!r.started || r.exit_code != 0) {
      throw BadInput(study.path + ": survey " + survey.name + ": benthic-synth refuses its "
                     "options: " + (r.started ? error : argv.front() + " could not be executed"));
    }
  }
}

SurveyFiles PrepareSurvey(const Study& study, const StudySurvey& survey,
                          const ToolContext& context) {
  if (!survey.IsSynthetic()) {
    SurveyFiles own{survey.left, survey.right, survey.calibration, survey.true_calibration,
                    survey.gt, survey.scale_bars, ""};
    for (const std::string* path : {&own.left, &own.calibration, &own.gt}) {
      if (!fs::exists(*path)) own.error = *path + " does not exist";
    }
    return own;
  }
  const fs::path surveys = fs::path(study.out) / "surveys";
  const std::string slug = Slug(survey.name);
  const std::string dir = (surveys / slug).string();
  const std::vector<std::string> args = SynthArguments(study, survey, dir);
  std::string key = std::string("benthic ") + kVersion + "\n";
  for (const std::string& a : args) key += a + "\n";
  const std::string key_path = (surveys / (slug + ".key")).string();
  SurveyFiles files = FilesOf(dir);
  if (!context.common.force && fs::is_regular_file(files.gt) && ReadText(key_path) == key) {
    spdlog::info("study: survey {} is up to date ({})", survey.name, dir);
    return files;
  }
  spdlog::info("study: rendering survey {} into {}", survey.name, dir);
  fs::remove(key_path);  // a render that dies half-way is never taken for the one before
  fs::create_directories(fs::path(study.out) / "logs");
  std::vector<std::string> run = args;
  run.insert(run.end(), {"--force", "--progress", "jsonl", "--log-level", context.common.log_level});
  if (context.common.threads > 0) run.insert(run.end(), {"--threads", std::to_string(context.common.threads)});
  const StageResult r = RunStage("synth-" + slug, ExecutableDir() + "/benthic-synth", run,
                                 study.out, context.progress);
  if (r.exit_code != 0) {
    files.scale_bars.clear();
    files.error = "benthic-synth failed (exit " + std::to_string(r.exit_code) + "): " +
                  r.last_error + "; its log is " + r.log_path;
    return files;
  }
  WriteIfChanged(key_path, key);
  return FilesOf(dir);  // the scale bars, when it drew them
}

std::string WriteRowConfig(const Study& study, const StudySystem& system, const std::string& slug,
                           const std::string& sfm_import, const std::string& scale_bars) {
  YAML::Node config(YAML::NodeType::Map);
  if (!system.pipeline.empty()) {
    try {
      config = YAML::LoadFile(system.pipeline);
    } catch (const YAML::Exception& e) {
      throw BadInput(system.pipeline + ": not a readable pipeline config: " + e.what());
    }
    if (!config.IsMap()) throw BadInput(system.pipeline + ": a pipeline config must be a mapping");
  }
  const StudyEvaluation& e = study.evaluation;
  YAML::Node eval = config["eval"];
  eval["scale"] = system.EvalScale();
  eval["crop"] = e.crop;
  eval["clip"] = e.clip;
  eval["bins"] = e.bins;
  eval["thresholds"] = e.thresholds;
  eval["heatmap-view"] = "gt";
  if (!sfm_import.empty()) config["sfm"]["import-colmap"] = sfm_import;
  if (!scale_bars.empty()) {  // absolute: the config may be read from another folder
    config["sfm"]["scale-bars"] = fs::absolute(scale_bars).lexically_normal().string();
  }
  YAML::Emitter out;
  out << config;
  const std::string path = (fs::path(study.out) / "configs" / (slug + ".yaml")).string();
  WriteIfChanged(path, std::string("# benthic-run study: the config of row ") + slug + " (from " +
                           (system.pipeline.empty() ? "the stages' defaults" : system.pipeline) +
                           " and the study's evaluation settings)\n" + out.c_str() + "\n");
  return path;
}

namespace {

// The pipeline on `run` in `project` with `config`; the row's outcome from its summary.
bool RunRowPipeline(RunOptions run, const std::string& project, const std::string& config,
                    StudyRow& row, const ToolContext& context) {
  CommonOptions common = context.common;
  common.project = project;
  common.config = config;
  const ToolContext row_context{common, context.progress, context.run};
  run.Check();
  const RunSummary summary = RunPipeline(run, row_context);
  bool ran = false;
  for (const StageOutcome& o : summary.stages) {
    row.seconds += o.seconds;
    ran = ran || (o.outcome != "skipped" && o.stage != "report");
    if (o.outcome == "failed" || o.outcome == "bad-input") row.reason = o.stage + ": " + o.reason;
  }
  if (!summary.ok) {
    row.outcome = "failed";
    row.bad_input = summary.exit_code == kExitBadInput;
    return false;
  }
  if (ran) row.outcome = "ok";
  return true;
}

// The row's eval, which its pipeline wrote into the project.
void Measured(StudyRow& row) {
  row.metrics = (fs::path(row.project) / "eval" / "metrics.json").string();
  row.heatmap = (fs::path(row.project) / "eval" / "heatmap.png").string();
}

}  // namespace

StudyRow RunPipelineRow(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                        StudyRow row, const ToolContext& context) {
  const std::string slug = Slug(row.name);
  row.project = (fs::path(study.out) / "runs" / slug).string();
  RunOptions run;
  if (system.images == "stereo") {
    if (survey.right.empty()) {
      row.outcome = "not run";
      row.reason = "the survey has no right images, which a stereo system needs";
      return row;
    }
    run.left = {survey.left};
    run.right = {survey.right};
  } else {
    run.images = {survey.left};
  }
  if (system.calibration == "true") {
    if (survey.true_calibration.empty() || !fs::exists(survey.true_calibration)) {
      row.outcome = "not run";
      row.reason = "the survey has no true calibration (true-calibration)";
      return row;
    }
    if (ReadText(survey.true_calibration) == ReadText(survey.calibration)) {
      row.outcome = "not run";
      row.reason = "the survey's given calibration is its true one: this row would be the same";
      return row;
    }
  }
  if (system.scale_bars && survey.scale_bars.empty()) {
    row.outcome = "not run";
    row.reason = "the survey has no scale bars (benthic-synth's scale-bars option, or the "
                 "survey's scale-bars file)";
    return row;
  }
  run.calibration = {system.calibration == "true" ? survey.true_calibration : survey.calibration};
  run.gt = survey.gt;
  run.until = study.evaluation.until;
  const std::string config =
      WriteRowConfig(study, system, slug, "", system.scale_bars ? survey.scale_bars : "");
  const ProjectLock lock(row.project, "benthic-run study", true, kRunLockFileName);
  row.outcome = "up to date";
  if (RunRowPipeline(run, row.project, config, row, context)) {
    Measured(row);
  }
  return row;
}

bool RunImportPipeline(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                       const std::string& model, bool imported, StudyRow& row,
                       const ToolContext& context) {
  // One config for both halves (sfm's import-colmap is the model's folder, which need not
  // exist yet), so that the first half's stages stay up to date.
  const std::string config = WriteRowConfig(study, system, Slug(row.name), model);
  RunOptions run;
  if (!imported) {  // the project and its images
    run.images = {survey.left};
    run.calibration = {survey.calibration};
    run.until = "colour";
    return RunRowPipeline(run, row.project, config, row, context);
  }
  run.from = "sfm";
  run.until = study.evaluation.until;
  run.gt = survey.gt;
  if (!RunRowPipeline(run, row.project, config, row, context)) return false;
  Measured(row);
  return true;
}

}  // namespace benthic::study_detail
