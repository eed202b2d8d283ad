// The study-style table: one run from its metrics.json, or several (benthic-eval table).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/eval/eval.h"
#include "benthic/eval/report.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr std::size_t kStatColumns = 8;  // the numeric columns before the F-scores

std::string FName(double threshold, const char* suffix) {
  std::ostringstream name;
  name << "F@" << std::lround(threshold * 1000) << "mm" << suffix;
  return name.str();
}

// `visible`: the --gt-visible F-scores follow the whole mesh's.
std::vector<std::string> Header(const std::vector<double>& thresholds, bool visible) {
  std::vector<std::string> h = {"System",     "Mean [m]",     "Std Dev [m]", "RMS [m]",
                                "Median [m]", "P95 [m]",      "Max [m]",     "Hausdorff [m]",
                                "GT->Model Mean [m]"};
  for (double t : thresholds) h.push_back(FName(t, ""));
  if (visible) {
    for (double t : thresholds) h.push_back(FName(t, " visible"));
  }
  h.push_back("Scale");
  return h;
}

bool AnyVisible(const std::vector<TableEntry>& rows) {
  return std::any_of(rows.begin(), rows.end(),
                     [](const TableEntry& r) { return !r.visible_f_scores.empty(); });
}

std::string Format(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

bool Measured(const TableEntry& row) { return !row.values.empty(); }

// The first measured row: its thresholds head the F-score columns.
const TableEntry* FirstMeasured(const std::vector<TableEntry>& rows) {
  for (const TableEntry& row : rows) {
    if (Measured(row)) return &row;
  }
  return nullptr;
}

void CheckSameThresholds(const std::vector<TableEntry>& rows) {
  const TableEntry* first = FirstMeasured(rows);
  for (const TableEntry& row : rows) {
    if (Measured(row) && row.thresholds != first->thresholds) {
      throw BadInput("run '" + row.label + "' used other --thresholds than run '" +
                     first->label + "'; a table needs the same thresholds in every row");
    }
  }
}

bool AnyNote(const std::vector<TableEntry>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const TableEntry& r) { return !r.note.empty(); });
}

enum class Column { kStat, kFScore, kScale };

// The table's cells, row by row after the header: `number` formats a figure of its column's
// kind, a row without figures has `missing` in each, the note ends the row when any row has
// one.
struct Layout {
  std::vector<std::string> header;
  bool visible = false, notes = false;
  std::size_t columns = 0;  // the figures' columns, after System
};

Layout LayoutOf(const std::vector<TableEntry>& rows) {
  CheckSameThresholds(rows);
  Layout l;
  const TableEntry* first = FirstMeasured(rows);
  l.visible = AnyVisible(rows);
  l.notes = AnyNote(rows);
  l.header = Header(first ? first->thresholds : std::vector<double>{}, l.visible);
  l.columns = l.header.size() - 1;
  if (l.notes) l.header.push_back("Note");
  return l;
}

template <typename Number>
std::vector<std::string> Cells(const TableEntry& row, const Layout& l, const Number& number,
                               const std::string& missing) {
  std::vector<std::string> cells;
  if (!Measured(row)) {
    cells.assign(l.columns, missing);
  } else {
    for (std::size_t i = 0; i + 1 < row.values.size(); ++i) {
      cells.push_back(number(row.values[i], i >= kStatColumns ? Column::kFScore : Column::kStat));
    }
    if (l.visible) {
      for (std::size_t i = 0; i < row.thresholds.size(); ++i) {
        cells.push_back(row.visible_f_scores.empty() ? missing
                                                     : number(row.visible_f_scores[i], Column::kFScore));
      }
    }
    cells.push_back(number(row.values.back(), Column::kScale));
  }
  return cells;
}

}  // namespace

TableEntry TableEntryOf(const std::string& metrics_json, const std::string& source) {
  TableEntry e;
  try {
    const nlohmann::json j = nlohmann::json::parse(metrics_json);
    if (j.value("format", "") != "benthic-eval-metrics") {
      throw BadInput(source + ": not a benthic-eval metrics.json (no format "
                     "'benthic-eval-metrics')");
    }
    if (j.at("version").get<int>() > 1) {
      throw BadInput(source + ": metrics version " + std::to_string(j.at("version").get<int>()) +
                     " is newer than this benthic-eval reads (1); update benthic");
    }
    e.label = j.at("label").get<std::string>();
    const auto& m = j.at("model_to_gt");
    e.values = {m.at("mean"),   m.at("std"), m.at("rms"),
                m.at("median"), m.at("p95"), m.at("max"),
                j.at("hausdorff").at("symmetric"), j.at("gt_to_model").at("mean")};
    for (const auto& t : j.at("thresholds")) {
      e.thresholds.push_back(t.at("threshold_m"));
      e.values.push_back(t.at("f_score"));
    }
    // The model's scale: ICP's fitted one, or with the scale held the camera centres' (how far
    // off a metric model's own scale is), when there are poses.
    double scale = j.at("alignment").at("gt_from_model").at("scale");
    const bool held = j.at("alignment").value("scale_mode", "fixed") != "free";
    if (held && j.contains("poses") && j.at("poses").is_object() &&
        j.at("poses").value("similarity_scale", 0.0) > 0) {
      scale = j.at("poses").at("similarity_scale");
    }
    e.values.push_back(scale);
    if (j.contains("gt_visible") && !j.at("gt_visible").is_null()) {
      for (const auto& t : j.at("gt_visible").at("thresholds")) {
        e.visible_f_scores.push_back(t.at("f_score"));
      }
      if (e.visible_f_scores.size() != e.thresholds.size()) {
        throw BadInput(source + ": gt_visible has " + std::to_string(e.visible_f_scores.size()) +
                       " thresholds, the run " + std::to_string(e.thresholds.size()));
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw BadInput(source + ": not a valid benthic-eval metrics.json (" + error.what() + ")");
  }
  return e;
}

std::string TableMarkdown(const std::vector<TableEntry>& rows) {
  if (rows.empty()) return "";
  const Layout l = LayoutOf(rows);
  std::string out = "|";
  for (const auto& h : l.header) out += " " + h + " |";
  out += "\n|---|";
  for (std::size_t i = 1; i < l.header.size(); ++i) out += i <= l.columns ? "---:|" : "---|";
  out += "\n";
  for (const TableEntry& row : rows) {
    const auto number = [](double value, Column kind) {
      return Format(value, kind == Column::kScale ? "%.5f" : kind == Column::kFScore ? "%.3f" : "%.4f");
    };
    out += "| " + row.label + " |";
    for (const std::string& cell : Cells(row, l, number, "-")) out += " " + cell + " |";
    if (l.notes) out += " " + row.note + " |";
    out += "\n";
  }
  return out;
}

std::string TableCsv(const std::vector<TableEntry>& rows) {
  if (rows.empty()) return "";
  const Layout l = LayoutOf(rows);
  std::string out;
  for (std::size_t i = 0; i < l.header.size(); ++i) {
    if (i) out += ',';
    out += CsvField(l.header[i]);
  }
  out += "\n";
  const auto number = [](double value, Column) { return Format(value, "%.9g"); };
  for (const TableEntry& row : rows) {
    out += CsvField(row.label);
    for (const std::string& cell : Cells(row, l, number, "")) out += "," + cell;
    if (l.notes) out += "," + CsvField(row.note);
    out += "\n";
  }
  return out;
}

void TableOptions::Register(OptionRegistry& r) {
  r.Add("runs", &runs, "benthic-eval output folders (or their metrics.json), one row each")
      .positional = true;
  r.Add("out", &out, "the Markdown table to write (table.csv is written beside it)");
}

void TableOptions::Check() const {
  if (runs.empty()) throw BadInput("benthic-eval table: give one or more eval folders");
  if (out.empty()) throw BadInput("--out is required: the table.md to write");
  if (fs::path(out).extension() != ".md") {
    throw BadInput("--out " + out + ": the table must be a .md file (the .csv goes beside it)");
  }
}

std::size_t AssembleTable(const TableOptions& options, bool force) {
  const std::string csv_path = fs::path(options.out).replace_extension(".csv").string();
  for (const std::string& path : {options.out, csv_path}) {
    if (!force && fs::exists(path)) {
      throw BadInput("--out " + options.out + ": " + path + " already exists; pass --force to "
                     "replace it");
    }
  }
  std::vector<TableEntry> rows;
  for (const std::string& run : options.runs) {
    const std::string path = fs::is_directory(run) ? (fs::path(run) / "metrics.json").string() : run;
    std::ifstream in(path);
    if (!in) throw BadInput(path + ": cannot be read (is " + run + " a benthic-eval --out folder?)");
    std::stringstream text;
    text << in.rdbuf();
    rows.push_back(TableEntryOf(text.str(), path));
  }
  const std::string markdown = TableMarkdown(rows), csv = TableCsv(rows);
  CheckDirectoryCanBeWritten(fs::path(options.out).parent_path().empty()
                                 ? "."
                                 : fs::path(options.out).parent_path().string());
  WriteFileAtomic(options.out, markdown);
  WriteFileAtomic(csv_path, csv);
  return rows.size();
}

}  // namespace benthic
