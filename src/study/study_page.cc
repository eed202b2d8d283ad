// index.html: the study's table, figures and runs on one page (study_page.h).
#include "study_page.h"

#include <filesystem>

#include "benthic/core/version.h"
#include "benthic/report/html.h"

namespace benthic::study_detail {
namespace {
namespace fs = std::filesystem;
using namespace benthic::html;

// The tank study's published figures (mean and standard deviation of the Hausdorff distance,
// metres), for reference beside the table.
constexpr const char* kPublished =
    "| system | mean [m] | std [m] |\n|---|---:|---:|\n"
    "| low-cost stereo | 0.021 | 0.020 |\n| low-cost mono | 0.045 | 0.040 |\n"
    "| high-end stereo | 0.012 | 0.012 |\n| high-end mono | 0.032 | 0.029 |\n"
    "| commercial tool, high-end images | 0.044 | 0.030 |\n"
    "| commercial tool, low-cost images | 0.046 | 0.049 |\n";

std::string Settings(const Study& study) {
  std::vector<std::vector<std::string>> rows = {
      {"study file", study.path},
      {"benthic", kVersion},
      {"synthetic surveys", "scale " + Num(study.scale) + ", " +
                                (study.frames > 0 ? std::to_string(study.frames) + " frames"
                                                  : "benthic-synth's default frames")},
      {"measured", "the " + study.evaluation.until + " of each row, crop " + study.evaluation.crop +
                       ", colour scale 0 to " + Num(study.evaluation.clip) + " m"}};
  for (const StudySurvey& s : study.surveys) {
    std::string what;
    for (const auto& [key, value] : s.synth) what += (what.empty() ? "" : ", ") + key + " " + value;
    rows.push_back({"survey " + s.name, s.IsSynthetic() ? "benthic-synth: " + what : s.left});
  }
  for (const StudySystem& s : study.systems) {
    rows.push_back({"system " + s.name,
                    (!s.peer.empty()        ? s.peer
                     : s.pipeline.empty() ? std::string("benthic, the stages' defaults")
                                          : "benthic, " + fs::path(s.pipeline).filename().string()) +
                        ", images " + s.images + ", calibration " + s.calibration + ", scale " +
                        s.EvalScale()});
  }
  return Table({"setting", "value"}, rows);
}

std::string Runs(const Study& study, const std::vector<StudyRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const StudyRow& r : rows) {
    std::string report = "-";
    const fs::path page = fs::path(r.project) / "report" / "index.html";
    if (!r.project.empty() && fs::is_regular_file(page)) {
      const std::string link = fs::relative(page, study.out).generic_string();
      report = "<a href=\"" + Escape(link) + "\">report</a>";
    }
    cells.push_back({Escape(r.name), Escape(r.outcome), Num(r.seconds, 4), report,
                     Escape(r.reason)});
  }
  return Table({"row", "outcome", "seconds (this run)", "survey report", "why"}, cells, true);
}

std::string Figures(const std::vector<StudyRow>& rows, const std::vector<std::string>& figures) {
  std::string html;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (figures[i].empty()) continue;
    html += "<figure class=\"row-figure\"><img src=\"" + Escape(figures[i]) + "\" alt=\"" +
            Escape(rows[i].name) + "\"><figcaption>" + Escape(rows[i].name) +
            "</figcaption></figure>\n";
  }
  return html.empty() ? NotAvailable("no row was measured") : html;
}

}  // namespace

std::string StudyPage(const Study& study, const std::vector<StudyRow>& rows,
                      const std::string& table_markdown, const std::vector<std::string>& figures,
                      const std::string& histogram_svg) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>Study: " + Escape(study.path) + "</title>\n<style>" + PageStyle() +
                     "</style>\n</head>\n<body>\n<h1>Study: " + Escape(study.path) + "</h1>\n";
  html += "<section id=\"table\"><h2>The table</h2>\n" + MarkdownTable(table_markdown) +
          "<p>Mean, Std Dev and the rest: the distances from each row's model to the ground-truth "
          "mesh after alignment (ICP; a free scale for the rows marked free), metres. Scale: the "
          "model's scale against the truth (ICP's fitted one for a free row; for a held row, the "
          "scale of a similarity from its camera centres to the true ones).</p>\n" + Details("The published table (the tank study)",
                                                      MarkdownTable(kPublished)) +
          "</section>\n";
  html += "<section id=\"histogram\"><h2>Error distributions</h2>\n" +
          (histogram_svg.empty() ? NotAvailable("no row was measured")
                                 : "<figure id=\"histogram-plot\">" + histogram_svg + "</figure>") +
          "</section>\n";
  html += "<section id=\"figures\"><h2>Errors seen from above</h2>\n<p>Every row's model coloured "
          "by its distance to the ground truth, over the ground truth's footprint, on one colour "
          "scale.</p>\n" + Figures(rows, figures) + "</section>\n";
  html += "<section id=\"runs\"><h2>The runs</h2>\n" + Runs(study, rows) + "</section>\n";
  html += "<section id=\"settings\"><h2>Settings</h2>\n" + Settings(study) + "</section>\n";
  return html + "<script>" + ImageCheckScript() + "</script>\n</body>\n</html>\n";
}

}  // namespace benthic::study_detail
