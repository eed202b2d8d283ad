#pragma once
// The pipeline's stages as benthic-run starts them (private to run): each stage's executable
// and the arguments it gets, and asking a stage whether it is up to date.
#include <string>
#include <vector>

#include "benthic/core/tool.h"
#include "benthic/run/run.h"

namespace benthic::run_detail {

// The executable of `stage` beside benthic-run: "<dir>/benthic-<stage>".
std::string StageExecutable(const std::string& tools_dir, const std::string& stage);

// The arguments of one stage's run (without argv[0] and without --force): the project, the
// config file, the common options passed on, init's inputs, eval's model and ground truth.
std::vector<std::string> StageArguments(const std::string& stage, const RunOptions& options,
                                        const CommonOptions& common);

// What eval measures: the furthest product in the project of the stages up to `until` (a stage,
// or auto/eval: all of them): the textured OBJ, the mesh, the dense cloud or the sparse points,
// so that a run --until mesh measures the mesh, never an older texture. A path in the project.
std::string FinalProduct(const std::string& project, const std::string& until);

struct StatusAnswer {
  StageStatus status;
  std::string error;  // the stage refused its options (exit 2): its message; "" otherwise
};

// What `benthic-<stage> arguments... --status` says, asked in this process (core/tool.h
// StatusOfArguments): `error` is the stage's message when it refuses its arguments (what it
// would exit 2 for), else `status`; eval keeps no record (EvalStatus says the rest).
StatusAnswer AskStatus(const std::string& stage, const std::vector<std::string>& arguments);

// For a program benthic-run does not link (benthic-report): its message when it refuses
// `arguments` (run with --dump-config, exit 2), "" when it takes them.
std::string OptionsErrorOf(const std::string& executable,
                           const std::vector<std::string>& arguments);

// eval is up to date when <project>/eval/ holds metrics.json and the key benthic-run wrote
// after the last successful eval is `key`.
StageStatus EvalStatus(const std::string& project, const std::string& key);

// eval's record: the arguments, the config file's bytes and the stamps of the model and the
// ground truth; written into <project>/eval/ after a successful eval.
std::string EvalKey(const std::vector<std::string>& arguments, const RunOptions& options,
                    const CommonOptions& common);
std::string EvalRecordPath(const std::string& project);

// Before anything runs: BadInput when benthic-report is not installed beside benthic-run, or
// refuses the options of the config's `report` section (asked with --dump-config, only when
// the config has that section).
void CheckReport(const CommonOptions& common);

}  // namespace benthic::run_detail
