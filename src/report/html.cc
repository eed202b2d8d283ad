#include "html.h"

#include <cstdio>
#include <sstream>

namespace benthic::report_detail {

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Num(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value == 0 ? 0.0 : value);  // no "-0"
  return text;
}

std::string NotAvailable(const std::string& why) {
  return "<p class=\"na\">not available: " + Escape(why) + "</p>\n";
}

std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, bool raw) {
  std::string html = "<table>\n<tr>";
  for (const std::string& h : header) html += "<th>" + Escape(h) + "</th>";
  html += "</tr>\n";
  for (const auto& row : rows) {
    html += "<tr>";
    for (const std::string& cell : row) html += "<td>" + (raw ? cell : Escape(cell)) + "</td>";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string Details(const std::string& summary, const std::string& html) {
  return "<details><summary>" + Escape(summary) + "</summary>" + html + "</details>";
}

namespace {

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {  // after the leading '|'
    if (line[i] != '|') {
      cell += line[i];
      continue;
    }
    const std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    cell.clear();
  }
  return cells;
}

}  // namespace

std::string MarkdownTable(const std::string& markdown) {
  std::istringstream in(markdown);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() != '|') continue;
    if (line.find("---") != std::string::npos) continue;  // the separator row
    rows.push_back(Cells(line));
  }
  if (rows.empty()) return "";
  const std::vector<std::string> header = rows.front();
  rows.erase(rows.begin());
  return Table(header, rows);
}

}  // namespace benthic::report_detail
