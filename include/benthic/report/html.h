#pragma once
// Writing HTML and SVG pages (the survey report, the study's page): escaping, numbers, and the
// pieces every section uses.
#include <string>
#include <vector>

namespace benthic::html {

// Text for HTML content and attribute values: & < > " escaped.
std::string Escape(const std::string& text);
// A number with up to `digits` significant digits ("%.*g"): SVG coordinates, figures.
std::string Num(double value, int digits = 6);
// "<p class="na">not available: why</p>", the line of a section whose input is missing.
std::string NotAvailable(const std::string& why);
// A table: the header cells, then the rows; every cell escaped unless `raw` (cells that are
// already HTML).
std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, bool raw = false);
// <details><summary>summary</summary>html</details>
std::string Details(const std::string& summary, const std::string& html);
// The pages' style sheet (the body of a <style> element).
std::string PageStyle();
// A script that marks each <img> as loaded or not (data-state="loaded" or "missing") once the
// page has loaded, and says so under one that did not load (the body of a <script> element).
std::string ImageCheckScript();
// A Markdown table (benthic-eval's table.md: '|' rows, the second a separator) as an HTML
// table; "" when `markdown` holds none.
std::string MarkdownTable(const std::string& markdown);

}  // namespace benthic::html

namespace benthic::report_detail {
using namespace benthic::html;  // the report's sections use them unqualified
}  // namespace benthic::report_detail
