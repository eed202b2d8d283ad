#include "benthic/core/progress.h"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "benthic/core/error.h"

namespace benthic {

NullProgressSink& NoProgress() {
  static NullProgressSink sink;
  return sink;
}

Progress::Progress(ProgressSink& sink, std::string stage, std::string step, std::size_t total,
                   double min_interval_s)
    : sink_(sink),
      stage_(std::move(stage)),
      step_(std::move(step)),
      total_(total),
      min_interval_s_(min_interval_s),
      start_(std::chrono::steady_clock::now()) {
  Emit(0, true);
}

Progress::~Progress() {
  try {
    Finish();
  } catch (...) {  // a renderer failing must not end the program from a destructor
  }
}

void Progress::Advance(std::size_t items) {
  const std::size_t done = done_.fetch_add(items) + items;
  Emit(done, done >= total_);
}


void Progress::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_ || completion_reported_) {
      finished_ = true;
      return;
    }
  }
  Emit(std::max(done_.load(), total_), true);
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
}

void Progress::Emit(std::size_t done, bool force) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || completion_reported_) return;
  // Read the count again under the lock: a thread that counted earlier may report later, and
  // reports must never go backwards.
  done = std::max(done, done_.load());
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!force && last_emit_s_ >= 0 && elapsed - last_emit_s_ < min_interval_s_) return;
  last_emit_s_ = elapsed;
  ProgressEvent event;
  event.stage = stage_;
  event.step = step_;
  event.done = std::min(done, total_);
  event.total = total_;
  event.elapsed_s = elapsed;
  if (event.done > 0) {
    event.eta_s = elapsed / static_cast<double>(event.done) *
                  static_cast<double>(event.total - event.done);
  }
  completion_reported_ = event.done >= event.total;
  sink_.Report(event);
}

std::string ProgressEventJson(const ProgressEvent& e) {
  nlohmann::json j;
  j["stage"] = e.stage;
  j["step"] = e.step;
  j["done"] = e.done;
  j["total"] = e.total;
  j["elapsed_s"] = std::round(e.elapsed_s * 1000.0) / 1000.0;
  if (e.eta_s >= 0) {
    j["eta_s"] = std::round(e.eta_s * 1000.0) / 1000.0;
  } else {
    j["eta_s"] = nullptr;
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

namespace {

class JsonLinesSink : public ProgressSink {
 public:
  explicit JsonLinesSink(std::FILE* out) : out_(out) {}
  void Report(const ProgressEvent& e) override {
    std::fprintf(out_, "%s\n", ProgressEventJson(e).c_str());
    std::fflush(out_);
  }

 private:
  std::FILE* out_;
};

class BarSink : public ProgressSink {
 public:
  explicit BarSink(std::FILE* out) : out_(out) {}
  void Report(const ProgressEvent& e) override {
    constexpr int kWidth = 30;
    const double fraction = e.total ? static_cast<double>(e.done) / e.total : 1.0;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    std::string eta = e.eta_s >= 0 ? std::to_string(static_cast<long>(e.eta_s + 0.5)) + "s" : "?";
    std::fprintf(out_, "\r%s: %-20.20s [%s] %zu/%zu  %.0fs elapsed, eta %s   ", e.stage.c_str(),
                 e.step.c_str(), bar.c_str(), e.done, e.total, e.elapsed_s, eta.c_str());
    if (e.done >= e.total) std::fputc('\n', out_);
    std::fflush(out_);
  }

 private:
  std::FILE* out_;
};

}  // namespace

ProgressStyle ResolveProgressStyle(const std::string& name, std::FILE* stream) {
  if (name == "bar") return ProgressStyle::kBar;
  if (name == "jsonl") return ProgressStyle::kJsonLines;
  if (name == "none") return ProgressStyle::kNone;
  if (name == "auto") return isatty(fileno(stream)) ? ProgressStyle::kBar : ProgressStyle::kNone;
  throw BadInput("--progress is '" + name + "'; it must be one of auto, bar, jsonl, none");
}

std::unique_ptr<ProgressSink> MakeProgressSink(ProgressStyle style, std::FILE* stream) {
  switch (style) {
    case ProgressStyle::kBar:
      return std::make_unique<BarSink>(stream);
    case ProgressStyle::kJsonLines:
      return std::make_unique<JsonLinesSink>(stream);
    case ProgressStyle::kNone:
      break;
  }
  return std::make_unique<NullProgressSink>();
}

}  // namespace benthic
