#pragma once
// Running another program and reading what it writes, line by line (private to run): the one
// way benthic-run starts the stages, each as its own process, so that a crash is that stage's
// failure and its memory goes back to the system when it ends.
#include <functional>
#include <string>
#include <vector>

namespace benthic::run_detail {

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

}  // namespace benthic::run_detail
