#include "benthic/report/html.h"

#include <cstdio>
#include <sstream>

namespace benthic::html {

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

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 2em auto; max-width: 1100px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
p.na { color: #a33; font-style: italic; }
pre { font-size: 0.8em; background: #f7f7f7; padding: 0.5em; max-width: 60em; overflow: auto; }
.nowrap { white-space: nowrap; }
img, svg { max-width: 100%; height: auto; }
figure { margin: 0.5em 0; } figcaption { font-size: 0.9em; color: #555; }
.swatch { display: inline-block; width: 1em; height: 1em; vertical-align: middle;
          border: 1px solid #888; margin: 0 0.2em 0 0.8em; }
nav a { margin-right: 0.8em; }
)";

// Marks each image as loaded or not (data-state) and says so under one that did not load.
constexpr const char* kScript = R"(
window.addEventListener('load', function () {
  document.querySelectorAll('img').forEach(function (img) {
    var ok = img.complete && img.naturalWidth > 0;
    img.setAttribute('data-state', ok ? 'loaded' : 'missing');
    if (!ok) {
      var note = document.createElement('p');
      note.className = 'na';
      note.textContent = 'not available: ' + img.getAttribute('src') + ' did not load';
      img.after(note);
    }
  });
});
)";

}  // namespace

std::string PageStyle() { return kStyle; }
std::string ImageCheckScript() { return kScript; }

}  // namespace benthic::html
