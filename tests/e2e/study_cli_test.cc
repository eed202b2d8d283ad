// benthic-run study on a small study, as a researcher runs it: a quarter-scale survey, benthic's
// stereo and mono systems and a peer that is not installed; the table's rows and columns, the
// figures in one view, the page in a real browser, a second run that reuses every result, and
// a bad study file refused before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>

#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

// A PNG's width and height, from its header.
std::pair<int, int> PngSize(const std::string& path) {
  const std::string bytes = ReadTextFile(path);
  const auto word = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = at; i < at + 4; ++i) v = v * 256 + static_cast<unsigned char>(bytes.at(i));
    return v;
  };
  return {word(16), word(20)};
}

// The table's rows (without the header and separator), each split into its cells.
std::vector<std::vector<std::string>> Rows(const std::string& markdown) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line.substr(1));
    for (std::string cell; std::getline(cells_in, cell, '|');) {
      cells.push_back(cell.substr(1, cell.size() - 2));
    }
    rows.push_back(cells);
  }
  rows.erase(rows.begin(), rows.begin() + 2);
  return rows;
}

class StudyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = dir_ / "study";
    WriteTextFile(dir_ / "small.yaml",
                  "out: " + out_ + "\nsurveys:\n  - name: high-end\n"
                  "    synth: {scene: tank, rig: highend, seed: 7}\nsystems:\n"
                  "  - name: stereo\n    pipeline: " BENTHIC_SOURCE_DIR "/configs/pipelines/stereo.yaml\n"
                  "  - name: mono\n    pipeline: " BENTHIC_SOURCE_DIR "/configs/pipelines/mono.yaml\n"
                  "    images: left\n"
                  "  - name: OpenMVS\n    peer: openmvs\n");
  }
  // The study at quarter scale, 8 frames (the options override the file), with BENTHIC_PEERS
  // as `peers` ("": unset).
  CommandResult Study(const std::string& peers = "") const {
    const std::string env = peers.empty() ? "env -u BENTHIC_PEERS" : "env BENTHIC_PEERS=" + Quote(peers);
    return RunCommand(env + " OMP_WAIT_POLICY=passive " + Quote(Tool("benthic-run")) +
                      " study " + Quote(dir_ / "small.yaml") +
                      " --scale 0.25 --frames 8 --progress none");
  }
  ScratchDir dir_;
  std::string out_;
};

TEST_F(StudyCli, RunsEveryRowAndReusesThemTheSecondTime) {
  CommandResult r = Study();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string table = ReadTextFile(out_ + "/table.md");
  const auto rows = Rows(table);
  ASSERT_EQ(rows.size(), 3u) << table;
  EXPECT_NE(table.find("| System | Mean [m] | Std Dev [m] | RMS [m] | Median [m] | P95 [m] |"),
            std::string::npos) << table;
  EXPECT_NE(table.find("| F@5mm | F@10mm | F@20mm | Scale | Note |"), std::string::npos) << table;
  ASSERT_EQ(rows[0].size(), 14u);
  EXPECT_EQ(rows[0][0], "high-end stereo");
  EXPECT_EQ(rows[1][0], "high-end mono");
  EXPECT_EQ(rows[2][0], "high-end OpenMVS");
  // Stereo is metric: its Scale (the camera centres' similarity, with the scale held) is 1
  // within 0.5 % (measured 1.00085); mono's is ICP's fitted one, arbitrary. Both are close to
  // the ground truth where they have a surface (measured: stereo median 3.4 mm, mono 2.9 mm).
  EXPECT_NEAR(std::stod(rows[0][12]), 1.0, 0.005);
  EXPECT_GT(std::abs(std::stod(rows[1][12]) - 1.0), 0.05);
  for (int i : {0, 1}) EXPECT_LT(std::stod(rows[i][4]), 0.01) << rows[i][0] << " median";
  EXPECT_EQ(rows[2][1], "-");
  EXPECT_NE(rows[2][13].find("not run: OpenMVS is not a Debian package"), std::string::npos);
  EXPECT_NE(ReadTextFile(out_ + "/table.csv").find("high-end OpenMVS,,"), std::string::npos);

  // The heatmaps show one view: the ground truth's footprint at one size.
  const auto stereo = PngSize(out_ + "/figures/high-end-stereo.png");
  EXPECT_EQ(PngSize(out_ + "/figures/high-end-mono.png"), stereo);
  EXPECT_GT(stereo.first, 500);
  const std::string svg = ReadTextFile(out_ + "/figures/histogram.svg");
  const std::regex polyline("<polyline");
  EXPECT_EQ(std::distance(std::sregex_iterator(svg.begin(), svg.end(), polyline),
                          std::sregex_iterator()),
            2);
  for (const char* row : {"high-end-stereo", "high-end-mono"}) {
    EXPECT_TRUE(fs::is_regular_file(out_ + "/runs/" + row + "/report/index.html")) << row;
    EXPECT_TRUE(fs::is_regular_file(out_ + "/configs/" + std::string(row) + ".yaml")) << row;
  }
  EXPECT_NE(ReadTextFile(out_ + "/configs/high-end-mono.yaml").find("scale: free"),
            std::string::npos);

  // The page in headless Chromium: every section, both heatmaps loaded, the reports linked.
  const std::string chromium = Chromium();
  if (!chromium.empty()) {
    const CommandResult page = RunCommand(
        "timeout 120 " + Quote(chromium) + " --headless --disable-gpu --no-sandbox --no-first-run "
        "--disable-background-networking --user-data-dir=" + Quote(dir_ / "chromium") +
        " --virtual-time-budget=10000 --dump-dom " + Quote("file://" + out_ + "/index.html"));
    ASSERT_EQ(page.exit_code, 0) << page.err;
    for (const char* id : {"table", "histogram", "figures", "runs", "settings"}) {
      EXPECT_NE(page.out.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
    }
    const std::regex img(R"re(<img src="([^"]+)"[^>]*data-state="(\w+)")re");
    int loaded = 0;
    for (auto it = std::sregex_iterator(page.out.begin(), page.out.end(), img);
         it != std::sregex_iterator(); ++it) {
      EXPECT_EQ((*it)[2], "loaded") << (*it)[1];
      ++loaded;
    }
    EXPECT_EQ(loaded, 2);
    EXPECT_NE(page.out.find("href=\"runs/high-end-stereo/report/index.html\""), std::string::npos);
  }

  // Nothing changed: the survey, every stage and every output are reused as they are.
  const std::string json = ReadTextFile(out_ + "/study.json");
  const auto stamp = fs::last_write_time(out_ + "/table.md");
  r = Study();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("study: survey high-end is up to date"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(" runs: "), std::string::npos) << r.err;  // no stage ran
  EXPECT_EQ(ReadTextFile(out_ + "/table.md"), table);
  EXPECT_EQ(fs::last_write_time(out_ + "/table.md"), stamp);
  EXPECT_NE(ReadTextFile(out_ + "/study.json").find("\"outcome\": \"up to date\""),
            std::string::npos);
  EXPECT_NE(json.find("\"outcome\": \"ok\""), std::string::npos);

  // BENTHIC_PEERS without OpenMVS's programs: still not run, and the reason names what is missing.
  fs::create_directories(dir_ / "peers/bin");
  r = Study(dir_ / "peers");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(ReadTextFile(out_ + "/table.md").find("peers/bin/InterfaceCOLMAP is missing"),
            std::string::npos) << ReadTextFile(out_ + "/table.md");
}

TEST_F(StudyCli, ABadStudyFileRunsNothing) {
  WriteTextFile(dir_ / "bad.yaml", "out: " + out_ + "\nsurveys:\n  - name: a\n"
                "    synth: {scene: tank}\nsystems:\n  - name: x\n    peer: metashape\n");
  const CommandResult r = RunCommand(Quote(Tool("benthic-run")) + " study " +
                                     Quote(dir_ / "bad.yaml") + " --progress none");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:7: 'peer' is 'metashape'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_));
  const CommandResult none = RunCommand(Quote(Tool("benthic-run")) + " study --progress none");
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("takes one study file"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace benthic
