#pragma once
// benthic-run: a dive's whole pipeline in one command, and batches of dives. docs/run.md
// describes it.
//
// The stages run in order, each as its own executable found beside benthic-run: init, colour,
// features, match, sfm, mvs, mesh, texture, and eval when a ground-truth mesh is given. Every
// stage gets the same --config file (a pipeline preset of configs/pipelines/, or the user's):
// its section of that file holds the stage's own options, under their long names.
//
// Before anything runs, every stage of the range is asked `--status` with that config: this
// checks its options (exit 2 names the bad key) and says whether its last successful run still
// stands. Then, in order: an up-to-date stage is skipped (and says so) unless a stage before it
// ran in this invocation; a stage whose killed run had the same work resumes (runs without
// --force); any other stage reruns with --force, as do all the stages after a stage that ran.
// Each stage's stderr goes to <project>/logs/<stage>.log (appended, one header per run) and to
// this process's log; its progress (JSON lines on its stdout) is shown under the run's own.
#include <string>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"

namespace benthic {

struct RunOptions {
  std::vector<std::string> left;   // benthic-init's inputs, passed on as they are
  std::vector<std::string> right;
  std::vector<std::string> images; // a mono survey instead of left/right
  std::vector<std::string> calibration;
  std::string gt;                  // a ground-truth mesh: the run ends with benthic-eval
  std::string from = "init";       // the first stage to consider
  std::string until = "auto";      // the last stage to run; auto: eval with --gt, else texture

  void Register(OptionRegistry& registry);
  void Check() const;
};

struct StageOutcome {
  std::string stage;
  std::string outcome;  // skipped (up to date), success, failed, bad-input, not-run
  std::string reason;   // why skipped or rerun, or the failure's last error line
  double seconds = 0;
};

struct RunSummary {
  std::vector<StageOutcome> stages;
  bool ok = true;       // every stage that ran succeeded
  int exit_code = 0;    // 0, or the failing stage's exit code (2 bad input, 1 otherwise)
};

// The pipeline's stage names in order.
const std::vector<std::string>& PipelineStageNames();

// Runs the pipeline on `options` in context.common.project with context.common.config.
// BadInput (nothing run) when a stage's options are wrong or a stage of the range is not
// installed; a stage that fails ends the run: its outcome and exit code are in the summary.
RunSummary RunPipeline(const RunOptions& options, const ToolContext& context);

}  // namespace benthic
