// benthic-run on a small synthetic survey, as a user runs it: the stages in order with their
// logs and the report, a second run that skips every stage, a changed option that reruns its
// stage and the ones after it, the report in a real browser, a killed run that resumes, a batch
// that goes on past a broken dive, and bad input refused before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "benthic/core/project.h"
#include "benthic/report/report.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

std::size_t StageRuns(const std::string& project) {
  return Project::Open(project).Db().ReadStageRuns().size();
}

// One 8-frame tank survey for the suite, and a pipeline config whose match section suits it.
constexpr const char* kEveryStage[] = {"init", "colour", "features", "match", "sfm",
                                       "mvs",  "mesh",   "texture",  "eval"};

class RunCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    config_ = *dir_ / "pipeline.yaml";
    const CommandResult r =
        RunCommand(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig highend "
                   "--scale 0.25 --frames 8 --out " + Quote(survey_));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // eval without ICP: the poses align the model well enough here, at a third of the time.
    WriteTextFile(config_, "match:\n  pairs: sequential\n  overlap: 4\neval:\n  icp: false\n");
  }
  static void TearDownTestSuite() { delete dir_; }

  // benthic-run on the survey into `project`, until `until`, with `extra` options.
  static std::string Run(const std::string& project, const std::string& until,
                         const std::string& extra = "", const std::string& config = config_) {
    return Quote(Tool("benthic-run")) + " --progress none --project " + Quote(project) +
           " --left " + Quote(survey_ + "/left") + " --right " + Quote(survey_ + "/right") +
           " --calibration " + Quote(survey_ + "/calibration.yaml") + " --config " +
           Quote(config) + " --until " + until + " " + extra;
  }

  static std::string Gt() { return "--gt " + Quote(survey_ + "/gt/mesh.ply"); }

  // The suite's project, made by the whole pipeline (benthic-run --until texture --gt, so it
  // ends with eval) when a test first needs it; `first` gets that run's stderr.
  static std::string PipelineProject(std::string* first = nullptr) {
    static CommandResult made;
    const std::string p = *dir_ / "pipeline";
    if (made.exit_code < 0) made = RunCommand(Run(p, "texture", Gt()));
    EXPECT_EQ(made.exit_code, 0) << made.err;
    if (first) *first = made.err;
    return p;
  }

  static ScratchDir* dir_;
  static std::string survey_, config_;
  ScratchDir scratch_;
};
ScratchDir* RunCli::dir_ = nullptr;
std::string RunCli::survey_, RunCli::config_;

TEST_F(RunCli, RunsTheStagesThenSkipsThemAndRerunsFromAChangedOption) {
  CommandResult r;
  const std::string p = PipelineProject(&r.err);
  ASSERT_FALSE(HasFailure());
  EXPECT_NE(r.err.find("run: the report is " + (fs::absolute(p) / "report/index.html").string()),
            std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_regular_file(p + "/report/index.html"));
  for (const char* stage : kEveryStage) {
    EXPECT_NE(r.err.find(std::string("run: ") + stage + " runs"), std::string::npos) << stage;
    const std::string log = ReadTextFile(p + "/logs/" + stage + ".log");
    EXPECT_NE(log.find("benthic-" + std::string(stage)), std::string::npos) << log;
    EXPECT_NE(log.find("== exit 0"), std::string::npos) << log;
  }
  // The product: a textured mesh (an OBJ with its materials and textures), which eval measured
  // against the true surface, its colours included.
  for (const char* file : {"texture/mesh.obj", "texture/mesh.mtl", "texture/mesh_0.png",
                           "texture/mesh-colours.ply", "mesh/mesh.ply"}) {
    EXPECT_TRUE(fs::is_regular_file(p + "/" + file)) << file;
  }
  std::ifstream metrics(p + "/eval/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(metrics);
  EXPECT_NE(m["model"].dump().find("texture/mesh.obj"), std::string::npos) << m["model"].dump();
  // The mesh's bound on this survey (mesh_cli_test.cc: median 3.5 mm at depth 10).
  EXPECT_LT(m["model_to_gt"]["median"].get<double>(), 0.005) << m.dump(2);
  EXPECT_TRUE(m.contains("photometric")) << m.dump(2);
  // The texture's colours decoded as benthic-texture encoded them (its --gamma, 2.2).
  EXPECT_DOUBLE_EQ(m["options"]["model-gamma"].get<double>(), 2.2) << m["options"].dump();
  const std::string obj = ReadTextFile(p + "/texture/mesh.obj");
  ASSERT_FALSE(obj.empty());
  const std::size_t runs = StageRuns(p);

  // Nothing changed: every stage says it is up to date, nothing is recorded or rewritten.
  r = RunCommand(Run(p, "texture", Gt()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stage : kEveryStage) {
    EXPECT_NE(r.err.find(std::string("run: ") + stage + " skipped: up to date"),
              std::string::npos) << stage << "\n" << r.err;
  }
  EXPECT_EQ(StageRuns(p), runs);
  EXPECT_TRUE(ReadTextFile(p + "/texture/mesh.obj") == obj);
  EXPECT_NE(r.err.find("run: report skipped: up to date"), std::string::npos) << r.err;

  // A changed sfm option: init to match are skipped, sfm and mvs run again.
  const std::string changed = scratch_ / "changed.yaml";
  WriteTextFile(changed, ReadTextFile(config_) + "sfm:\n  max-error: 3\n");
  r = RunCommand(Run(p, "mvs", "", changed));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stage : {"init", "colour", "features", "match"}) {
    EXPECT_NE(r.err.find(std::string("run: ") + stage + " skipped"), std::string::npos) << stage;
  }
  EXPECT_NE(r.err.find("run: sfm runs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("its options differ"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run: mvs runs"), std::string::npos) << r.err;
  EXPECT_EQ(StageRuns(p), runs + 2);
}

// The values of every src and href attribute in `html`.
std::vector<std::string> Links(const std::string& html) {
  static const std::regex attribute(R"re(\b(src|href)\s*=\s*"([^"]*)")re", std::regex::icase);
  std::vector<std::string> links;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    links.push_back((*it)[2]);
  }
  return links;
}

// The remote URLs that the page itself asked for in Chromium's net log: requests whose network
// isolation key is the page's (file://), as opposed to the browser's own background requests.
std::vector<std::string> PageRequests(const std::string& net_log) {
  const nlohmann::json log = nlohmann::json::parse(ReadTextFile(net_log), nullptr, false);
  EXPECT_TRUE(log.is_object() && log.contains("events")) << net_log << " is not a net log";
  std::vector<std::string> urls;
  if (!log.is_object()) return urls;
  for (const nlohmann::json& e : log.value("events", nlohmann::json::array())) {
    const nlohmann::json params = e.value("params", nlohmann::json::object());
    const std::string url = params.value("url", "");
    if (params.value("network_isolation_key", "").find("file://") != std::string::npos &&
        url.rfind("file:", 0) != 0 && url.rfind("data:", 0) != 0) {
      urls.push_back(url);
    }
  }
  return urls;
}

// The report of the suite's project (the whole pipeline, with benthic-run's ground-truth
// evaluation of its textured mesh in P/eval), loaded by headless Chromium: every section, image
// and plot is there, every image loaded, and the page asks for nothing remote.
TEST_F(RunCli, ReportOpensInHeadlessChromiumWithEverySection) {
  const std::string chromium = Chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (tools/setup.sh installs it)";
  const std::string built = PipelineProject();
  ASSERT_FALSE(HasFailure());
  // A copy of what the report reads, so that the suite's project stays as benthic-run left it.
  const std::string p = scratch_ / "p";
  for (const char* part : {"database.db", "sparse", "dense/fused.ply", "dense/fused.ply.vis",
                           "images", "logs", "eval", "mesh", "texture"}) {
    fs::create_directories(fs::path(p + "/" + part).parent_path());
    fs::copy(built + "/" + part, p + "/" + part, fs::copy_options::recursive);
  }
  CommandResult r;
  r = RunCommand(Quote(Tool("benthic-run")) + " report --progress none --project " + Quote(p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = (fs::absolute(p) / "report/index.html").string();
  EXPECT_NE(r.err.find("run: the report is " + page), std::string::npos) << r.err;

  const std::string net_log = scratch_ / "net.json";
  r = RunCommand("timeout 120 " + Quote(chromium) + " --headless --disable-gpu --no-sandbox "
                 "--no-first-run --disable-background-networking --user-data-dir=" +
                 Quote(scratch_ / "chromium") + " --virtual-time-budget=10000 --log-net-log=" +
                 Quote(net_log) + " --dump-dom " + Quote("file://" + page));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string& dom = r.out;
  for (const std::string& id : ReportSectionIds()) {
    EXPECT_NE(dom.find("<section id=\"" + id + "\">"), std::string::npos) << id;
  }
  for (const char* figure : {"trajectory-plot", "reprojection-histogram", "eval-histogram"}) {
    const std::size_t at = dom.find(std::string("<figure id=\"") + figure + "\">");
    ASSERT_NE(at, std::string::npos) << figure;
    EXPECT_EQ(dom.find("<svg", at), dom.find('>', at) + 1) << figure << ": no inline SVG";
  }
  // The coverage map, six thumbnails (first, middle, last: original and corrected), the mesh
  // view and the heat map, each loaded (the page's script marks it) from a file in report/.
  std::size_t images = 0;
  static const std::regex img(R"re(<img src="([^"]+)"[^>]*data-state="(\w+)")re");
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), img); it != std::sregex_iterator();
       ++it, ++images) {
    EXPECT_EQ((*it)[2], "loaded") << (*it)[1];
    EXPECT_TRUE(fs::is_regular_file(p + "/report/" + (*it)[1].str())) << (*it)[1];
  }
  EXPECT_EQ(images, 9u) << dom;
  for (const char* file : {"coverage.png", "mesh-view.png", "eval-heatmap.png",
                           "thumbs/frame-0-colour.png", "thumbs/frame-7-original.png"}) {
    EXPECT_NE(dom.find(std::string("src=\"") + file + "\""), std::string::npos) << file;
  }
  EXPECT_EQ(dom.find(".png did not load"), std::string::npos) << "an image did not load";
  for (const std::string& link : Links(dom)) {
    EXPECT_FALSE(link.rfind("http:", 0) == 0 || link.rfind("https:", 0) == 0 ||
                 link.rfind("//", 0) == 0) << "a remote resource: " << link;
  }
  EXPECT_TRUE(PageRequests(net_log).empty()) << PageRequests(net_log).front();
}

TEST_F(RunCli, KilledRunResumesAndFinishes) {
  const std::string p = scratch_ / "p";
  // Killed (SIGKILL) once features has started: its process gets SIGTERM as its parent dies.
  const CommandResult killed = RunCommand(
      "(exec " + Run(p, "sfm") + ") 2>/dev/null & pid=$!; i=0; while [ ! -f " +
      Quote(p + "/logs/features.log") + " ] && [ $i -lt 1200 ]; do sleep 0.05; i=$((i+1)); done; "
      "sleep 0.3; kill -9 $pid; wait $pid; echo killed=$?");
  ASSERT_NE(killed.out.find("killed=137"), std::string::npos) << killed.out << killed.err;
  const CommandResult r = RunCommand(Run(p, "sfm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("run: init skipped: up to date"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_regular_file(p + "/sparse/points3D.txt"));
  // No stage of the killed run is left running: every stage's latest run ended.
  for (const StageRunRow& row : Project::Open(p).Db().ReadStageRuns()) {
    if (row.outcome == "running") {
      bool later = false;
      for (const StageRunRow& other : Project::Open(p).Db().ReadStageRuns()) {
        later = later || (other.stage == row.stage && other.run_id.value > row.run_id.value);
      }
      EXPECT_TRUE(later) << row.stage << " was left running";
    }
  }
}

// A stage log that cannot be written (here a folder in its place) does not fail the stage, but
// the run says so, naming it.
TEST_F(RunCli, AStageLogThatCannotBeWrittenIsNamed) {
  const std::string p = scratch_ / "p";
  fs::create_directories(p + "/logs/init.log");
  const CommandResult r = RunCommand(Run(p, "init"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("run: " + p + "/logs/init.log: the stage's log could not be written"),
            std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_regular_file(p + "/database.db"));
}

TEST_F(RunCli, BatchGoesOnPastABrokenDiveAndNamesIt) {
  const std::string broken = scratch_ / "broken.yaml";
  WriteTextFile(broken, "K1: [this is not a calibration\n");
  const std::string batch = scratch_ / "dives.yaml";
  WriteTextFile(batch, "config: " + config_ + "\ndives:\n"
                "  - name: first\n    project: one\n    left: " + survey_ + "/left\n    right: " +
                survey_ + "/right\n    calibration: " + survey_ + "/calibration.yaml\n"
                "  - name: second\n    project: two\n    left: " + survey_ + "/left\n    right: " +
                survey_ + "/right\n    calibration: " + broken + "\n"
                "  - name: third\n    project: three\n    left: " + survey_ + "/left\n    right: " +
                survey_ + "/right\n    calibration: " + survey_ + "/calibration.yaml\n");
  const CommandResult r = RunCommand(Quote(Tool("benthic-run")) + " batch " + Quote(batch) +
                                     " --progress none --until features");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("| first | ok |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| third | ok |"), std::string::npos) << r.out;
  const std::size_t second = r.out.find("| second | FAILED |");
  ASSERT_NE(second, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("broken.yaml", second), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_regular_file(scratch_ / "one/database.db"));
  EXPECT_TRUE(fs::is_regular_file(scratch_ / "three/database.db"));
  EXPECT_FALSE(fs::exists(scratch_ / "two/database.db"));
}

TEST_F(RunCli, BadInputIsRefusedBeforeAnythingRuns) {
  struct Case {
    std::string config, extra, message;
  };
  const std::string p = scratch_ / "p";
  for (const Case& c : std::vector<Case>{
           {"msv:\n  engine: stereo\n", "", "unknown key 'msv'"},
           {"sfm:\n  max-error: -1\n", "", "max-error"},
           {"mvs:\n  no-such-option: 1\n", "", "unknown key 'no-such-option' in section 'mvs'"},
           {"", "--from sfm --until colour", "--from sfm comes after --until colour"},
           {"", "--until eval", "--until eval needs --gt"},
           {"report:\n  map-size: 10\n", "", "benthic-report refuses its options"}}) {
    const std::string config = scratch_ / "c.yaml";
    WriteTextFile(config, c.config);
    const CommandResult r = RunCommand(Run(p, "mvs", c.extra, config) + " " + c.extra);
    EXPECT_EQ(r.exit_code, 2) << c.config << c.extra << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.config << "\n" << r.err;
    EXPECT_FALSE(fs::exists(p)) << c.config << c.extra;
  }
  const CommandResult missing =
      RunCommand(Quote(Tool("benthic-run")) + " --progress none --project " + Quote(p) +
                 " --left " + Quote(scratch_ / "nowhere") + " --right " +
                 Quote(survey_ + "/right") + " --calibration " +
                 Quote(survey_ + "/calibration.yaml") + " --until mvs");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find(scratch_ / "nowhere"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(p));
  const std::string batch = scratch_ / "bad.yaml";
  WriteTextFile(batch, "dives:\n  - project: x\n    lefty: a\n");
  const CommandResult bad_batch =
      RunCommand(Quote(Tool("benthic-run")) + " batch " + Quote(batch) + " --progress none");
  EXPECT_EQ(bad_batch.exit_code, 2) << bad_batch.err;
  EXPECT_NE(bad_batch.err.find("bad.yaml:3: unknown key 'lefty'"), std::string::npos)
      << bad_batch.err;
  const CommandResult no_project = RunCommand(Quote(Tool("benthic-run")) +
                                              " report --progress none --project " + Quote(p));
  EXPECT_EQ(no_project.exit_code, 2) << no_project.err;
  EXPECT_NE(no_project.err.find("there is no project in " + p), std::string::npos) << no_project.err;
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace benthic
