#pragma once
// benthic-run: a dive's whole pipeline in one command, and batches of dives. docs/run.md
// describes it.
//
// The stages run in order, each as its own executable found beside benthic-run: init, colour,
// features, match, sfm, mvs, mesh, texture (--from and --until choose a range), then eval of
// the furthest product when a ground-truth mesh is given. Every stage gets the same --config
// file (a pipeline preset of configs/pipelines/, or the user's): its section of that file
// holds the stage's own options, under their long names.
//
// Before anything runs, every stage of the range is asked `--status` with that config: this
// checks its options (exit 2 names the bad key) and says whether its last successful run still
// stands. Then, in order: an up-to-date stage is skipped (and says so) unless a stage before it
// ran in this invocation; a stage whose killed run had the same work resumes (runs without
// --force); any other stage reruns with --force, as do all the stages after a stage that ran.
// Each stage's stderr goes to <project>/logs/<stage>.log (appended, one header per run) and to
// this process's log; its progress (JSON lines on its stdout) is shown under the run's own.
#include <optional>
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
  std::string until = "auto";      // the last stage to run (then eval, with gt); auto: texture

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
// After the stages (whether they worked or not) it writes logs/run.json (unless every stage
// was skipped) and the report (WriteProjectReport), whose outcome is the summary's last entry
// (stage "report").
RunSummary RunPipeline(const RunOptions& options, const ToolContext& context);

// The outcomes of the last benthic-run that ran a stage in a project, <project>/logs/run.json,
// for the report:
//   {"format": "benthic-run-summary", "version": 1, "ok": true, "exit_code": 0,
//    "stages": [{"stage": "init", "outcome": "skipped", "reason": "...", "seconds": 0.0}, ...]}
// written atomically. It holds no time stamp, so that two runs that did the same thing write
// the same bytes.
std::string RunSummaryPath(const std::string& project);
std::string RunSummaryJson(const RunSummary& summary);
// The summary in `path`; nullopt when the file does not exist; BadInput naming it when it is
// malformed, of another format or of a newer version.
std::optional<RunSummary> ReadRunSummary(const std::string& path);

// The survey report, <project>/report/index.html, written by benthic-report (an executable
// beside benthic-run, the one that links the image module, so that benthic-run itself starts
// in milliseconds): run as a process like a stage, with the common options and the config
// file, its log in logs/report.log. Unless `force`, it is skipped when nothing it reads has
// changed since the report the last run wrote (the key in report/benthic-run.key: the stamps
// of the database and of every product the report shows, the bytes of logs/run.json and of
// the config, the benthic version). The outcome's stage is "report": skipped, success, failed
// or bad-input.
StageOutcome WriteProjectReport(const ToolContext& context, bool force);

}  // namespace benthic

namespace benthic {

// A batch file (benthic-run batch FILE): the dives to process in turn with one pipeline.
//
//   config: pipelines/stereo.yaml     # optional; relative paths are relative to this file
//   dives:
//     - name: dive-07                 # optional; default: the project folder's name
//       project: projects/dive-07
//       left: dive-07/left            # or images: for a mono dive
//       right: dive-07/right
//       calibration: dive-07/calibration.yaml
//       gt: dive-07/gt/mesh.ply       # optional
struct BatchDive {
  std::string name;
  std::string project;
  RunOptions run;
};

struct Batch {
  std::string config;
  std::vector<BatchDive> dives;
};

// benthic-run batch's own options: the batch file (a bare word).
struct BatchOptions {
  std::vector<std::string> file;
  std::string from = "init";   // as RunOptions', for every dive
  std::string until = "auto";

  void Register(OptionRegistry& registry);
  void Check() const;  // exactly one file
};

// BadInput naming the file and line for: a missing or unreadable file, YAML that is not a
// mapping with a non-empty `dives` list, an unknown key, a dive without a project, two dives
// with one project.
Batch ReadBatch(const std::string& path);

struct DiveResult {
  std::string name;
  std::string project;
  bool ok = false;
  std::string message;  // the failing stage and why, or "" when it worked
  RunSummary run;
  // From the products: registered frames (or images, mono) of the sparse model, its points,
  // the dense cloud's points, the mesh's faces; -1 when the product does not exist.
  long long registered = -1, sparse_points = -1, dense_points = -1, faces = -1;
};

// Runs every dive in turn (going on past a failed one); `context` carries the common options
// (its project is ignored: each dive has its own). The config is the batch's, unless
// --config was given.
std::vector<DiveResult> RunBatch(const Batch& batch, const BatchOptions& options,
                                 const ToolContext& context);

// The summary table in Markdown: dive, outcome, registered, points, dense points, faces, the
// seconds of each stage and the message.
std::string BatchTable(const std::vector<DiveResult>& results);

}  // namespace benthic
