// Section "stages": each stage's runs from stage_runs, and the last benthic-run's outcomes
// (report/report.h).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>

#include "benthic/run/run.h"
#include "benthic/report/html.h"
#include "sections.h"

namespace benthic::report_detail {
namespace {

// Seconds since the epoch of an ISO 8601 UTC time as stage_runs holds it
// ("2026-12-17T21:13:35.444Z"); a negative number when it is not one.
double EpochSeconds(const std::string& iso) {
  std::tm tm{};
  double seconds = 0;
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%lf", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &seconds) != 6) {
    return -1;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(timegm(&tm)) + seconds;
}

std::string Duration(const StageRunRow& run) {
  if (run.ended_at.empty()) return run.outcome == "running" ? "(did not end)" : "";
  const double start = EpochSeconds(run.started_at), end = EpochSeconds(run.ended_at);
  return start < 0 || end < 0 ? "" : Num(end - start, 3) + " s";
}

std::string Options(const StageRunRow& run) {
  const nlohmann::json options = nlohmann::json::parse(run.options_json, nullptr, false);
  const std::string text = options.is_discarded() ? run.options_json : options.dump(2);
  return Details("options", "<pre>" + Escape(text) + "</pre>");
}

// "2026-12-17 21:13:35" of "2026-12-17T21:13:35.444Z", kept on one line.
std::string Started(const std::string& iso) {
  std::string text = iso.substr(0, 19);
  if (text.size() > 10 && text[10] == 'T') text[10] = ' ';
  return "<span class=\"nowrap\">" + Escape(text) + "</span>";
}

std::vector<std::string> Row(const StageRunRow& run) {
  return {Escape(run.stage), std::to_string(run.run_id.value), Escape(run.outcome),
          Started(run.started_at), "<span class=\"nowrap\">" + Duration(run) + "</span>",
          Escape(run.message), Options(run)};
}

const std::vector<std::string> kHeader = {"stage", "run", "outcome", "started (UTC)", "time",
                                          "message", "options"};

// The stages in the pipeline's order, then any other.
std::vector<std::string> StageOrder(const std::vector<StageRunRow>& runs) {
  std::vector<std::string> order = PipelineStageNames();
  for (const StageRunRow& r : runs) {
    if (std::find(order.begin(), order.end(), r.stage) == order.end()) order.push_back(r.stage);
  }
  return order;
}

std::string LastRun(const ReportInputs& in) {
  const std::optional<RunSummary> summary = ReadRunSummary(RunSummaryPath(in.project));
  const std::string title = "<h3>The last benthic-run that ran a stage</h3>\n";
  if (!summary) return title + NotAvailable("no benthic-run in this project (logs/run.json)");
  std::vector<std::vector<std::string>> rows;
  for (const StageOutcome& o : summary->stages) {
    rows.push_back({o.stage, o.outcome, o.outcome == "skipped" ? "" : Num(o.seconds, 3) + " s",
                    o.reason});
  }
  return title + "<p>" +
         std::string(summary->ok ? "every stage worked" : "it failed") + " (exit " +
         std::to_string(summary->exit_code) + ", logs/run.json; each stage's log is in logs/)</p>\n" +
         Table({"stage", "outcome", "time", "why"}, rows);
}

}  // namespace

std::string StagesSection(const ReportInputs& in) {
  const std::vector<StageRunRow> runs = in.db.Db().ReadStageRuns();
  std::vector<std::vector<std::string>> latest, earlier;
  for (const std::string& stage : StageOrder(runs)) {
    const StageRunRow* last = nullptr;
    for (const StageRunRow& r : runs) {
      if (r.stage != stage) continue;
      if (last != nullptr) earlier.push_back(Row(*last));
      last = &r;
    }
    if (last != nullptr) latest.push_back(Row(*last));
  }
  std::string html = "<p>Each stage's latest run in stage_runs (times from its start and end), " +
                     std::to_string(runs.size()) + " runs in all.</p>\n";
  html += latest.empty() ? NotAvailable("no stage has run in this project") : Table(kHeader, latest, true);
  if (!earlier.empty()) {
    html += Details(std::to_string(earlier.size()) + " earlier runs", Table(kHeader, earlier, true));
  }
  return html + LastRun(in);
}

}  // namespace benthic::report_detail
