#pragma once
// What every benthic executable shares: the common options, option parsing (flags, then the
// YAML config, with flags winning), logging, the thread limit, the progress renderer, the
// project's lock (core/project_lock.h: one writer at a time), exit codes and the record of the
// run in stage_runs.
//
// A tool's main is a few lines:
//
//   int main(int argc, char** argv) {
//     benthic::InitOptions options;
//     return benthic::RunTool(argc, argv, {"benthic-init", "init", "Creates a project..."},
//                             options, [&](benthic::ToolContext& ctx) {
//                               benthic::CreateProject(options, ctx);
//                             });
//   }
#include <functional>
#include <string>
#include <vector>

#include "benthic/core/database.h"
#include "benthic/core/options.h"
#include "benthic/core/progress.h"
#include "benthic/core/project_lock.h"

namespace benthic {

class Project;

struct CommonOptions {
  std::string project;         // the project directory
  std::string config;          // a YAML file whose keys are the long option names
  int threads = 0;             // worker threads; 0 = one per core
  bool force = false;          // overwrite or redo what already exists
  std::string progress = "auto";   // auto, bar, jsonl, none
  std::string log_level = "info";  // trace, debug, info, warn, error, off
  bool dump_config = false;    // print the effective options as YAML and exit
  bool status = false;         // print whether the stage is up to date (StageStatus) and exit

  // `uses_project` false: the tool works outside projects (benthic-synth) and has no --project.
  void Register(OptionRegistry& registry, bool uses_project = true);
  void Check() const;

  bool uses_project = true;
};

// The names of the options that CommonOptions registers: every tool has them, and none of them
// changes a stage's result.
std::vector<std::string> CommonOptionNames();

struct ToolInfo {
  std::string executable;  // "benthic-init"
  std::string stage;       // "init": the name recorded in stage_runs
  std::string summary;     // one paragraph for --help
  bool uses_project = true;  // false: no --project option (benthic-synth writes --out)
  bool creates_project = false;  // true: the project folder may not exist yet (benthic-init)
  // The lock the tool holds in its project (core/project_lock.h): the project's, or benthic-run's
  // own (kRunLockFileName), since each stage it starts takes the project's.
  const char* lock_file = kProjectLockFileName;
  // For --status: the digest of the stage's inputs in the project (the stage's public
  // <Stage>InputsDigest; BadInput when they are not there yet), and what of the stage's own
  // output is missing from the project ("" when it is all there). A tool without
  // `inputs_digest` records no runs: --status says it cannot tell.
  std::function<std::string(const Project&)> inputs_digest = nullptr;
  std::function<std::string(const Project&)> missing_output = nullptr;
};

// For ToolInfo::missing_output: the first of `files` (relative to the project) that is not a
// file in the project, as "<project>/<file>"; "" when all are there.
std::string FirstMissingFile(const Project& project, const std::vector<std::string>& files);

// What --status prints (one JSON line: {"stage", "up_to_date", "resumable", "reason"}): the
// stage is up to date when its latest successful run in the project had the same stage options,
// inputs digest and benthic version (IsUpToDate) and its output is all there; it is resumable
// when its latest run, killed or failed, had the same options and inputs (SameWork): run
// without --force, it goes on from what that run finished. `reason` says which of these holds
// or differs. Nothing is written. benthic-run asks every stage this before running it.
struct StageStatus {
  bool up_to_date = false;
  bool resumable = false;
  std::string reason;
};
StageStatus StatusOf(const ToolInfo& info, const std::string& project_dir,
                     const std::string& options_json);
std::string StageStatusJson(const std::string& stage, const StageStatus& status);

// What a run knows about itself: recorded in stage_runs.
struct RunInfo {
  std::string stage;
  std::string started_at;    // ISO 8601 UTC
  std::string options_json;  // effective options (common + stage)
};

struct ToolContext {
  const CommonOptions& common;
  ProgressSink& progress;
  RunInfo run;
};

// Parses (the flags, then the --config file's top level and its section named info.stage),
// checks every value against its registration, and runs; returns the process exit code (0, 1
// or 2). `check` validates what the registrations cannot (throwing BadInput), `run` does the
// work.
int RunToolWithRegistry(int argc, char** argv, const ToolInfo& info, OptionRegistry& registry,
                        CommonOptions& common, const std::function<void()>& check,
                        const std::function<void(ToolContext&)>& run);

// The stage's own Check(), for a stage whose options need one beyond their registered ranges.
template <typename StageOptions>
void CheckStageOptions(const StageOptions& options) {
  if constexpr (requires { options.Check(); }) options.Check();
}

// A tool's registry: the common options, then the stage's own in their --help group.
template <typename StageOptions>
void RegisterTool(OptionRegistry& registry, CommonOptions& common, const ToolInfo& info,
                  StageOptions& options) {
  common.Register(registry, info.uses_project);
  registry.SetGroup(info.stage + " options");
  options.Register(registry);
}

template <typename StageOptions>
int RunTool(int argc, char** argv, const ToolInfo& info, StageOptions& options,
            const std::function<void(ToolContext&)>& run) {
  OptionRegistry registry;
  CommonOptions common;
  RegisterTool(registry, common, info, options);
  return RunToolWithRegistry(argc, argv, info, registry, common,
                             [&] { CheckStageOptions(options); }, run);
}

// Parses `args` (the arguments without the program's name) as RunToolWithRegistry does, and
// checks them, without running: the effective options as JSON, as stage_runs records them.
// BadInput for whatever the tool would refuse with exit 2.
std::string ParseToolArguments(const std::vector<std::string>& args, const ToolInfo& info,
                               OptionRegistry& registry, CommonOptions& common,
                               const std::function<void()>& check);

// What `<tool> args... --status` says, in this process: benthic-run asks every stage, and a
// process per stage would cost each one's start-up (about 0.85 s on Debian 12, the dynamic
// loader resolving the symbols of the ~260 libraries OpenImageIO and OpenCV bring in).
// BadInput when the tool would refuse the arguments.
template <typename StageOptions>
StageStatus StatusOfArguments(const std::vector<std::string>& args, const ToolInfo& info,
                              StageOptions& options) {
  OptionRegistry registry;
  CommonOptions common;
  RegisterTool(registry, common, info, options);
  const std::string json =
      ParseToolArguments(args, info, registry, common, [&] { CheckStageOptions(options); });
  return StatusOf(info, common.project, json);
}

// The row that a stage writes when it records itself inside its own transaction (benthic-init
// writes its record into the new database before it is put in place).
StageRunRow CompletedStageRun(const RunInfo& run, const std::string& inputs_digest,
                              const std::string& message);

}  // namespace benthic
