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

namespace benthic {

struct CommonOptions {
  std::string project;         // the project directory
  std::string config;          // a YAML file whose keys are the long option names
  int threads = 0;             // worker threads; 0 = one per core
  bool force = false;          // overwrite or redo what already exists
  std::string progress = "auto";   // auto, bar, jsonl, none
  std::string log_level = "info";  // trace, debug, info, warn, error, off
  bool dump_config = false;    // print the effective options as YAML and exit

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
};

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

template <typename StageOptions>
int RunTool(int argc, char** argv, const ToolInfo& info, StageOptions& options,
            const std::function<void(ToolContext&)>& run) {
  OptionRegistry registry;
  CommonOptions common;
  common.Register(registry, info.uses_project);
  registry.SetGroup(info.stage + " options");
  options.Register(registry);
  // A stage whose options need no check beyond their registered ranges has no Check().
  const auto check = [&] {
    if constexpr (requires { options.Check(); }) options.Check();
  };
  return RunToolWithRegistry(argc, argv, info, registry, common, check, run);
}

// The row that a stage writes when it records itself inside its own transaction (benthic-init
// writes its record into the new database before it is put in place).
StageRunRow CompletedStageRun(const RunInfo& run, const std::string& inputs_digest,
                              const std::string& message);

}  // namespace benthic
