// The study's outputs: table.md/.csv, figures/, study.json, and index.html (study_page.cc).
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/version.h"
#include "benthic/eval/report.h"
#include "benthic/study/study.h"
#include "study_detail.h"
#include "study_page.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;
using namespace study_detail;

// '|' and line breaks would end a Markdown cell.
std::string Cell(std::string text) {
  for (char& c : text) {
    if (c == '|') c = '/';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

// Each row's figures from its metrics.json, or its outcome as the row's note.
std::vector<TableEntry> Entries(const std::vector<StudyRow>& rows) {
  std::vector<TableEntry> entries;
  for (const StudyRow& row : rows) {
    TableEntry e;
    if (!row.metrics.empty() && fs::is_regular_file(row.metrics)) {
      e = TableEntryOf(ReadText(row.metrics), row.metrics);
    } else {
      e.note = Cell(row.outcome + (row.reason.empty() ? "" : ": " + row.reason));
    }
    e.label = Cell(row.name);
    entries.push_back(std::move(e));
  }
  return entries;
}

// Every measured row's histogram (metrics.json's shares), for one plot.
std::vector<HistogramSeries> Histograms(const std::vector<StudyRow>& rows) {
  std::vector<HistogramSeries> series;
  for (const StudyRow& row : rows) {
    if (row.metrics.empty() || !fs::is_regular_file(row.metrics)) continue;
    const nlohmann::json j = nlohmann::json::parse(ReadText(row.metrics), nullptr, false);
    if (!j.is_object() || !j.contains("histogram") || !j["histogram"].is_object()) continue;
    series.push_back({row.name, j["histogram"].value("percent", std::vector<double>{})});
  }
  return series;
}

nlohmann::json RowJson(const StudyRow& row, const TableEntry& entry, const std::string& figure) {
  nlohmann::json j = {{"name", row.name},       {"survey", row.survey},
                      {"system", row.system},   {"outcome", row.outcome},
                      {"reason", row.reason},   {"bad_input", row.bad_input},   {"seconds", row.seconds},
                      {"project", row.project}, {"metrics", row.metrics},
                      {"figure", figure}};
  if (!entry.values.empty()) {  // the table's figures: Mean, Std Dev, ..., Scale
    j["mean_m"] = entry.values[0];
    j["std_m"] = entry.values[1];
    j["scale"] = entry.values.back();
  }
  return j;
}

std::string StudyJson(const Study& study, const std::vector<StudyRow>& rows,
                      const std::vector<TableEntry>& entries,
                      const std::vector<std::string>& figures) {
  nlohmann::json surveys = nlohmann::json::array();
  for (const StudySurvey& s : study.surveys) {
    nlohmann::json synth = nlohmann::json::object();
    for (const auto& [key, value] : s.synth) synth[key] = value;
    surveys.push_back({{"name", s.name}, {"synth", synth}, {"left", s.left}, {"gt", s.gt}});
  }
  nlohmann::json systems = nlohmann::json::array();
  for (const StudySystem& s : study.systems) {
    systems.push_back({{"name", s.name}, {"peer", s.peer}, {"pipeline", s.pipeline},
                       {"images", s.images}, {"calibration", s.calibration},
                       {"scale", s.EvalScale()}});
  }
  nlohmann::json out_rows = nlohmann::json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out_rows.push_back(RowJson(rows[i], entries[i], figures[i]));
  }
  const StudyEvaluation& e = study.evaluation;
  nlohmann::json peers = nlohmann::json::object();
  const bool colmap_row = std::any_of(study.systems.begin(), study.systems.end(),
                                      [](const StudySystem& s) { return s.peer == "colmap"; });
  const std::string colmap = OnPath("colmap");
  if (colmap_row && !colmap.empty()) peers["colmap"] = ColmapVersion(colmap);
  const nlohmann::json j = {
      {"format", "benthic-study"}, {"version", 1}, {"benthic_version", kVersion},
      {"study_file", study.path}, {"scale", study.scale}, {"frames", study.frames},
      {"evaluation", {{"until", e.until}, {"crop", e.crop}, {"clip_m", e.clip},
                      {"bins", e.bins}, {"thresholds_mm", e.thresholds}}},
      {"peers", peers}, {"surveys", surveys}, {"systems", systems}, {"rows", out_rows}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace

void WriteStudyOutputs(const Study& study, const std::vector<StudyRow>& rows) {
  const fs::path out(study.out);
  fs::create_directories(out / "figures");
  const std::vector<TableEntry> entries = Entries(rows);
  const std::string table = TableMarkdown(entries);
  WriteIfChanged((out / "table.md").string(), table);
  WriteIfChanged((out / "table.csv").string(), TableCsv(entries));
  std::vector<std::string> figures;  // relative to the study's folder; "" for a row without
  for (const StudyRow& row : rows) {
    std::string figure;
    if (!row.heatmap.empty() && fs::is_regular_file(row.heatmap)) {
      figure = "figures/" + Slug(row.name) + ".png";
      WriteIfChanged((out / figure).string(), ReadText(row.heatmap));
    }
    figures.push_back(figure);
  }
  const std::vector<HistogramSeries> series = Histograms(rows);
  std::string histogram;
  if (!series.empty()) {
    histogram = HistogramsSvg(series, study.evaluation.clip,
                              "distance of each row's model to the ground truth");
    WriteIfChanged((out / "figures" / "histogram.svg").string(), histogram);
  }
  WriteIfChanged((out / "study.json").string(), StudyJson(study, rows, entries, figures));
  WriteIfChanged((out / "index.html").string(),
                 study_detail::StudyPage(study, rows, table, figures, histogram));
  spdlog::info("study: {} rows; the table is {}, the page {}", rows.size(),
               (out / "table.md").string(), (out / "index.html").string());
}

}  // namespace benthic
