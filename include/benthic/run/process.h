#pragma once
// Running another program (benthic-run's stages, benthic-study's surveys and peers): reading
// what it writes line by line, and a stage's run with its log kept in the project and its
// progress passed on. Each runs as its own process, so that a crash is that program's failure
// and its memory goes back to the system when it ends.
#include <functional>
#include <string>
#include <vector>

#include "benthic/core/progress.h"

namespace benthic {

using LineHandler = std::function<void(const std::string& line)>;

struct ProcessResult {
  int exit_code = -1;  // the program's exit code; 128 + N when it was killed by signal N
  bool started = true; // false: the program could not be executed at all
};

// Runs `argv` (argv[0] is the program's path) with the environment of this process, and calls
// `on_stdout` / `on_stderr` with each complete line (without its newline) as it arrives, in
// this thread. Returns when the program has ended and both streams are closed.
ProcessResult RunProcess(const std::vector<std::string>& argv, const LineHandler& on_stdout,
                         const LineHandler& on_stderr);

// The folder this executable is in (its siblings are the stages it runs).
std::string ExecutableDir();

struct StageResult {
  int exit_code = 0;
  double seconds = 0;
  std::string last_error;  // the last line it wrote on stderr that says "error", else its last
  std::string log_path;
};

// Runs `executable` with `arguments`. Its stderr is appended to <project>/logs/<stage>.log
// (after a header line with the command) and copied to this process's stderr; the JSON
// progress lines on its stdout go to `progress`, anything else it prints to the log and to
// this process's stdout.
StageResult RunStage(const std::string& stage, const std::string& executable,
                     const std::vector<std::string>& arguments, const std::string& project,
                     ProgressSink& progress);

// A progress event from one JSON line a stage printed (core/progress.h's format); false when
// the line is not one.
bool ParseProgressLine(const std::string& line, ProgressEvent& event);

}  // namespace benthic
