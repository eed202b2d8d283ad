// RunPipeline: the stages of one dive in order, each as its own process (run/run.h).
#include <chrono>
#include <filesystem>
#include <fstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/progress.h"
#include "benthic/core/project.h"
#include "benthic/run/run.h"
#include "stages.h"
#include "benthic/run/process.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;
using namespace run_detail;

// The stages from --from to --until, then eval of what they made when there is a ground truth.
std::vector<std::string> StageRange(const RunOptions& options) {
  const std::string until = options.until == "auto" ? "eval" : options.until;
  std::vector<std::string> range;
  bool in = false;
  for (const std::string& name : PipelineStageNames()) {
    in = in || name == options.from;
    if (in && name != "eval") range.push_back(name);
    if (name == until) break;
  }
  if (!options.gt.empty()) range.push_back("eval");
  return range;
}

// benthic-init's inputs that are plain paths (not globs) and do not exist: refused before
// anything runs, so that a typo leaves no project folder behind.
void CheckInitInputs(const RunOptions& options) {
  for (const auto* list : {&options.left, &options.right, &options.images, &options.calibration}) {
    for (const std::string& path : *list) {
      if (path.find_first_of("*?[") != std::string::npos) continue;
      if (!fs::exists(path)) throw BadInput(path + ": does not exist (a benthic-init input)");
    }
  }
}

struct PlannedStage {
  std::string name;
  std::string executable;
  std::vector<std::string> arguments;
  StageStatus status;
};

// Every stage of the range found and asked --status, before anything runs: a missing stage or
// options a stage refuses stop the run here (BadInput), with nothing run.
std::vector<PlannedStage> Plan(const RunOptions& options, const ToolContext& context) {
  const std::string tools = ExecutableDir();
  std::vector<std::string> range = StageRange(options);
  if (!range.empty() && range.front() == "init") {
    const bool no_inputs = options.left.empty() && options.images.empty();
    if (no_inputs && !ProjectExists(context.common.project)) {
      throw BadInput("there is no project in " + context.common.project +
                     ": give benthic-init's inputs (--left, --right, --calibration, or --images)");
    }
    if (no_inputs) {  // an existing project, rerun from its images as they were recorded
      spdlog::info("run: init skipped: the project exists and no images were given");
      range.erase(range.begin());
    } else {
      CheckInitInputs(options);
    }
  }
  std::vector<PlannedStage> plan;
  for (const std::string& stage : range) {
    if (!fs::is_regular_file(StageExecutable(tools, stage))) {
      throw BadInput("benthic-" + stage + " is not installed beside benthic-run (in " + tools +
                     "); build it, or end the run before it with --until");
    }
  }
  CheckReport(context.common);
  for (const std::string& stage : range) {
    PlannedStage p{stage, StageExecutable(tools, stage),
                   StageArguments(stage, options, context.common), {}};
    const StatusAnswer answer = AskStatus(stage, p.arguments);
    if (!answer.error.empty()) {
      throw BadInput("benthic-" + stage + " refuses its options, so nothing was run: " +
                     answer.error);
    }
    p.status = stage == "eval" ? EvalStatus(context.common.project,
                                            EvalKey(p.arguments, options, context.common))
                               : answer.status;
    plan.push_back(std::move(p));
  }
  return plan;
}

// The arguments of a stage's own run: --force unless it resumes its own killed run.
std::vector<std::string> RunArguments(const PlannedStage& stage, bool force) {
  std::vector<std::string> args = stage.arguments;
  if (force || stage.name == "eval") args.push_back("--force");
  return args;
}

// The report's outcome as the summary's last entry: a report that fails fails the run (exit 1,
// or 2 for bad input) unless a stage failed first.
void AddReport(RunSummary& summary, const StageOutcome& report) {
  summary.stages.push_back(report);
  if (!summary.ok || report.outcome == "success" || report.outcome == "skipped") return;
  summary.ok = false;
  summary.exit_code = report.outcome == "bad-input" ? kExitBadInput : kExitFailure;
}

}  // namespace

RunSummary RunPipeline(const RunOptions& options, const ToolContext& context) {
  const std::string& project = context.common.project;
  std::vector<PlannedStage> plan = Plan(options, context);
  fs::create_directories(fs::path(project) / "logs");
  RunSummary summary;
  Progress progress(context.progress, "run", "stages", plan.size());
  bool upstream_ran = false;
  for (PlannedStage& stage : plan) {
    StageOutcome outcome{stage.name, "", stage.status.reason, 0};
    if (stage.status.up_to_date && !upstream_ran && !context.common.force) {
      spdlog::info("run: {} skipped: {}", stage.name, stage.status.reason);
      outcome.outcome = "skipped";
      summary.stages.push_back(outcome);
      progress.Advance();
      continue;
    }
    if (upstream_ran && stage.name != "eval") {
      outcome.reason = "a stage before it ran";
    }
    if (stage.name == "eval") {  // what it measures is what the stages before it made
      stage.arguments = StageArguments(stage.name, options, context.common);
    }
    const bool force = context.common.force || !stage.status.resumable || upstream_ran;
    spdlog::info("run: {} runs{}: {}", stage.name, force ? "" : " (resuming)", outcome.reason);
    const StageResult result = RunStage(stage.name, stage.executable, RunArguments(stage, force),
                                        project, context.progress);
    outcome.seconds = result.seconds;
    upstream_ran = true;
    if (result.exit_code != 0) {
      outcome.outcome = result.exit_code == kExitBadInput ? "bad-input" : "failed";
      outcome.reason = result.last_error;
      summary.stages.push_back(outcome);
      summary.ok = false;
      summary.exit_code = result.exit_code == kExitBadInput ? kExitBadInput : kExitFailure;
      spdlog::error("run: {} failed (exit {}): {}; its log is {}", stage.name, result.exit_code,
                    result.last_error, result.log_path);
      break;
    }
    if (stage.name == "eval") {
      WriteFileAtomic(EvalRecordPath(project), EvalKey(stage.arguments, options, context.common) + "\n");
    }
    outcome.outcome = "success";
    summary.stages.push_back(outcome);
    progress.Advance();
  }
  for (std::size_t i = summary.stages.size(); i < plan.size(); ++i) {
    summary.stages.push_back({plan[i].name, "not-run", "a stage before it failed", 0});
  }
  // A run that skipped every stage leaves the last one's summary (and so the report) as it was.
  if (upstream_ran) WriteFileAtomic(RunSummaryPath(project), RunSummaryJson(summary));
  if (ProjectExists(project)) {
    AddReport(summary, WriteProjectReport(context, context.common.force));
  } else {  // init failed on a new project
    summary.stages.push_back({"report", "not-run", "there is no project to report on", 0});
  }
  return summary;
}

}  // namespace benthic
