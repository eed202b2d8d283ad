#pragma once
// One stage's run as a process (private to run): its log kept in the project, its progress
// passed on.
#include <string>
#include <vector>

#include "benthic/core/progress.h"

namespace benthic::run_detail {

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

}  // namespace benthic::run_detail
