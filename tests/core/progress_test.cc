#include "benthic/core/progress.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// Keeps every event; optionally sleeps inside Report (which runs under Progress's lock), so that
// other threads pile up waiting to report.
class RecordingSink : public ProgressSink {
 public:
  explicit RecordingSink(std::chrono::microseconds delay = {}) : delay_(delay) {}
  void Report(const ProgressEvent& event) override {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(event);
    if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
  }
  std::vector<ProgressEvent> Events() {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_;
  }

 private:
  std::chrono::microseconds delay_;
  std::mutex mutex_;
  std::vector<ProgressEvent> events_;
};

int CountCompletions(const std::vector<ProgressEvent>& events) {
  int n = 0;
  for (const auto& e : events) n += e.done == e.total;
  return n;
}

// Advances `progress` `total` times, split over `threads` threads.
void AdvanceFromThreads(Progress& progress, std::size_t total, int threads) {
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      for (std::size_t i = t; i < total; i += threads) progress.Advance();
    });
  }
  for (auto& w : workers) w.join();
}

TEST(Progress, FirstEventIsZeroWithStageAndStep) {
  RecordingSink sink;
  Progress progress(sink, "init", "probe images", 5);
  const auto events = sink.Events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].stage, "init");
  EXPECT_EQ(events[0].step, "probe images");
  EXPECT_EQ(events[0].done, 0u);
  EXPECT_EQ(events[0].total, 5u);
  EXPECT_LT(events[0].eta_s, 0);
}

TEST(Progress, SingleThreadReportsEveryItemOnce) {
  RecordingSink sink;
  {
    Progress progress(sink, "s", "t", 4, 0.0);
    for (int i = 0; i < 4; ++i) progress.Advance();
    progress.Finish();
  }
  const auto events = sink.Events();
  ASSERT_EQ(events.size(), 5u);
  for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(events[i].done, i);
  EXPECT_EQ(CountCompletions(events), 1);
  EXPECT_GE(events.back().eta_s, 0);
}

TEST(Progress, ManyThreadsEndWithOneCompletion) {
  constexpr std::size_t kTotal = 2000;
  RecordingSink sink;
  {
    Progress progress(sink, "s", "t", kTotal, 0.0);
    AdvanceFromThreads(progress, kTotal, 8);
    progress.Finish();  // after the last Advance: must not report a second completion
  }
  const auto events = sink.Events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().done, kTotal);
  EXPECT_EQ(events.back().total, kTotal);
  EXPECT_EQ(CountCompletions(events), 1);
}

TEST(Progress, ManyThreadsNeverReportADecrease) {
  constexpr std::size_t kTotal = 400;
  RecordingSink sink(std::chrono::microseconds(200));
  {
    Progress progress(sink, "s", "t", kTotal, 0.0);
    AdvanceFromThreads(progress, kTotal, 8);
  }
  const auto events = sink.Events();
  for (std::size_t i = 1; i < events.size(); ++i) {
    ASSERT_GE(events[i].done, events[i - 1].done) << "event " << i;
  }
}

TEST(Progress, FinishWithoutAdvanceReportsCompletion) {
  RecordingSink sink;
  {
    Progress progress(sink, "s", "t", 3, 0.0);
    progress.Advance();
    progress.Finish();
    progress.Finish();
  }
  const auto events = sink.Events();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events.back().done, 3u);
  EXPECT_EQ(CountCompletions(events), 1);
}

TEST(Progress, DestructorReportsCompletion) {
  RecordingSink sink;
  { Progress progress(sink, "s", "t", 10, 0.0); }
  const auto events = sink.Events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events.back().done, 10u);
}

TEST(Progress, NothingAfterCompletion) {
  RecordingSink sink;
  {
    Progress progress(sink, "s", "t", 2, 0.0);
    progress.Advance(2);
    progress.Advance();  // more than the total
  }
  const auto events = sink.Events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events.back().done, 2u);
}

TEST(Progress, ThrottlingKeepsFirstAndLast) {
  constexpr std::size_t kTotal = 1000;
  RecordingSink sink;
  {
    Progress progress(sink, "s", "t", kTotal, 3600.0);
    AdvanceFromThreads(progress, kTotal, 4);
  }
  const auto events = sink.Events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events.front().done, 0u);
  EXPECT_EQ(events.back().done, kTotal);
}

TEST(ProgressEventJson, HasEveryKey) {
  ProgressEvent e;
  e.stage = "init";
  e.step = "probe";
  e.done = 3;
  e.total = 10;
  e.elapsed_s = 1.23456;
  e.eta_s = 2.5;
  const auto j = nlohmann::json::parse(ProgressEventJson(e));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.size(), 6u);
  EXPECT_EQ(j["stage"], "init");
  EXPECT_EQ(j["step"], "probe");
  EXPECT_EQ(j["done"], 3);
  EXPECT_EQ(j["total"], 10);
  EXPECT_NEAR(j["elapsed_s"].get<double>(), 1.235, 1e-9);
  EXPECT_NEAR(j["eta_s"].get<double>(), 2.5, 1e-9);
}

TEST(ProgressEventJson, EtaIsNullBeforeAnyItem) {
  RecordingSink sink;
  Progress progress(sink, "s", "t", 5);
  const auto first = sink.Events().at(0);
  const auto j = nlohmann::json::parse(ProgressEventJson(first));
  ASSERT_TRUE(j.contains("eta_s"));
  EXPECT_TRUE(j["eta_s"].is_null());
  EXPECT_EQ(j["done"], 0);
}

TEST(ResolveProgressStyle, Names) {
  EXPECT_EQ(ResolveProgressStyle("bar", stderr), ProgressStyle::kBar);
  EXPECT_EQ(ResolveProgressStyle("jsonl", stderr), ProgressStyle::kJsonLines);
  EXPECT_EQ(ResolveProgressStyle("none", stderr), ProgressStyle::kNone);
  EXPECT_THROW(ResolveProgressStyle("bogus", stderr), BadInput);
}

TEST(ResolveProgressStyle, AutoOnAFileIsNone) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(ResolveProgressStyle("auto", file), ProgressStyle::kNone);
  std::fclose(file);
}

TEST(MakeProgressSink, JsonLinesWritesOneObjectPerLine) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    auto sink = MakeProgressSink(ProgressStyle::kJsonLines, file);
    Progress progress(*sink, "s", "t", 2, 0.0);
    progress.Advance();
    progress.Advance();
  }
  std::rewind(file);
  char line[512];
  std::vector<nlohmann::json> lines;
  while (std::fgets(line, sizeof(line), file)) lines.push_back(nlohmann::json::parse(line));
  std::fclose(file);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2]["done"], 2);
  EXPECT_EQ(lines[2]["total"], 2);
}

}  // namespace
}  // namespace benthic
