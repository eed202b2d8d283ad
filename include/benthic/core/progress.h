#pragma once
// Progress reporting: the library reports, the tool renders.
//
// Library code creates a `Progress` for each long step, with the number of work items, and
// calls `Advance()` as items finish (from any thread). The `ProgressSink` the tool passed in
// decides what a person or a script sees: a bar on a terminal, one JSON object per line, or
// nothing. Reports are throttled (at most one every `min_interval_s`, plus the first and last).
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

namespace benthic {

struct ProgressEvent {
  std::string stage;        // e.g. "init"
  std::string step;         // e.g. "probe images"
  std::size_t done = 0;     // items finished
  std::size_t total = 0;    // items in this step
  double elapsed_s = 0;     // since the step began
  double eta_s = -1;        // estimated seconds left; -1 when unknown
};

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void Report(const ProgressEvent& event) = 0;
};

// Discards everything (`--progress none`, and the default for library callers).
class NullProgressSink : public ProgressSink {
 public:
  void Report(const ProgressEvent&) override {}
};
NullProgressSink& NoProgress();

// One step of work with a known number of items. Thread-safe.
class Progress {
 public:
  Progress(ProgressSink& sink, std::string stage, std::string step, std::size_t total,
           double min_interval_s = 0.1);
  ~Progress();  // reports completion if Finish() was not called
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Advance(std::size_t items = 1);
  void Finish();

 private:
  void Emit(std::size_t done, bool force);

  ProgressSink& sink_;
  std::string stage_;
  std::string step_;
  std::size_t total_;
  double min_interval_s_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  double last_emit_s_ = -1;
  bool completion_reported_ = false;  // the done == total event went out
  bool finished_ = false;
};

// Renderers used by the tools.
enum class ProgressStyle { kBar, kJsonLines, kNone };

// "auto" is a bar when `stream` is a terminal and nothing otherwise; also "bar", "jsonl", "none".
ProgressStyle ResolveProgressStyle(const std::string& name, std::FILE* stream);
// A bar is drawn on `stream` (stderr); JSON lines go to `stream` (stdout) one object per line:
// {"stage":..,"step":..,"done":..,"total":..,"elapsed_s":..,"eta_s":..}
std::unique_ptr<ProgressSink> MakeProgressSink(ProgressStyle style, std::FILE* stream);
std::string ProgressEventJson(const ProgressEvent& event);

}  // namespace benthic
