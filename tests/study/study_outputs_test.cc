// The study's outputs from its rows: the table with every row (figures or why not), the
// figures copied, one histogram of every measured row, study.json and index.html.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "benthic/eval/report.h"
#include "benthic/study/study.h"
#include "testing/testing.h"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using namespace benthic::testing;

// A measured row: its metrics.json (mean `mean`, all samples in the first bin) and heatmap.
StudyRow MeasuredRow(const ScratchDir& dir, const std::string& name, double mean) {
  EvalResult r;
  r.label = "project folder";
  r.init = "poses";
  r.scale_mode = "fixed";
  r.crop = "gt-bbox";
  r.model_to_gt.mean = mean;
  r.model_to_gt.std = mean / 2;
  r.scores = {{0.005, 0.9, 0.5, 0.64}};
  r.histogram = HistogramPercent({mean, mean}, 0.12, 12);
  const std::string folder = dir / Slug(name);
  fs::create_directories(folder);
  WriteTextFile(folder + "/metrics.json", MetricsJson(r));
  WriteHeatmap(folder + "/heatmap.png", Raster{4, 2, std::vector<std::uint8_t>(24, 200)});
  StudyRow row;
  row.name = name;
  row.survey = "high-end";
  row.system = name.substr(name.find(' ') + 1);
  row.outcome = "ok";
  row.seconds = 12.5;
  row.metrics = folder + "/metrics.json";
  row.heatmap = folder + "/heatmap.png";
  return row;
}

TEST(StudyOutputs, TableFiguresPageAndRecord) {
  ScratchDir dir;
  Study study;
  study.path = "tank.yaml";
  study.out = dir / "study";
  study.surveys = {{"high-end", {{"scene", "tank"}, {"rig", "highend"}}, "", "", "", "", ""}};
  StudySystem stereo, peer;
  stereo.name = "stereo";
  peer.name = "OpenMVS";
  peer.peer = "openmvs";
  study.systems = {stereo, peer};
  StudyRow not_run;
  not_run.name = "high-end OpenMVS | peer";
  not_run.outcome = "not run";
  not_run.reason = "BENTHIC_PEERS is not set";
  const std::vector<StudyRow> rows = {MeasuredRow(dir, "high-end stereo", 0.004), not_run,
                                      MeasuredRow(dir, "high-end mono", 0.03)};
  WriteStudyOutputs(study, rows);

  const std::string table = ReadTextFile(study.out + "/table.md");
  EXPECT_NE(table.find("| System | Mean [m] | Std Dev [m] |"), std::string::npos) << table;
  EXPECT_NE(table.find("| high-end stereo | 0.0040 | 0.0020 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| high-end mono | 0.0300 | 0.0150 |"), std::string::npos) << table;
  // The row's name is the study's, not eval's label; a '|' would end its cell.
  EXPECT_EQ(table.find("project folder"), std::string::npos);
  EXPECT_NE(table.find("| high-end OpenMVS / peer | - |"), std::string::npos) << table;
  EXPECT_NE(table.find("| not run: BENTHIC_PEERS is not set |"), std::string::npos) << table;
  EXPECT_NE(ReadTextFile(study.out + "/table.csv").find("high-end mono,0.03,0.015,"),
            std::string::npos);

  EXPECT_EQ(ReadTextFile(study.out + "/figures/high-end-stereo.png"),
            ReadTextFile(rows[0].heatmap));
  EXPECT_TRUE(fs::is_regular_file(study.out + "/figures/high-end-mono.png"));
  EXPECT_FALSE(fs::exists(study.out + "/figures/high-end-openmvs-peer.png"));
  const std::string svg = ReadTextFile(study.out + "/figures/histogram.svg");
  EXPECT_NE(svg.find(">high-end stereo</text>"), std::string::npos);
  EXPECT_NE(svg.find(">high-end mono</text>"), std::string::npos);

  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(study.out + "/study.json"));
  EXPECT_EQ(j["format"], "benthic-study");
  ASSERT_EQ(j["rows"].size(), 3u);
  EXPECT_EQ(j["rows"][1]["outcome"], "not run");
  EXPECT_DOUBLE_EQ(j["rows"][2]["mean_m"].get<double>(), 0.03);
  EXPECT_EQ(j["rows"][0]["figure"], "figures/high-end-stereo.png");
  EXPECT_EQ(j["surveys"][0]["synth"]["rig"], "highend");

  const std::string page = ReadTextFile(study.out + "/index.html");
  for (const char* id : {"table", "histogram", "figures", "runs", "settings"}) {
    EXPECT_NE(page.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
  }
  EXPECT_NE(page.find("<img src=\"figures/high-end-mono.png\""), std::string::npos);
  EXPECT_NE(page.find("<figure id=\"histogram-plot\"><svg"), std::string::npos);
  EXPECT_NE(page.find("high-end OpenMVS / peer"), std::string::npos);  // in the table

  // Written again from the same rows, nothing changes, not even a file's time.
  const auto stamp = fs::last_write_time(study.out + "/index.html");
  WriteStudyOutputs(study, rows);
  EXPECT_EQ(fs::last_write_time(study.out + "/index.html"), stamp);
}

}  // namespace
}  // namespace benthic
