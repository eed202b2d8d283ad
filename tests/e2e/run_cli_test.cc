// benthic-run on a small synthetic survey, as a user runs it: the stages in order with their
// logs, a second run that skips every stage, a changed option that reruns its stage and the
// ones after it, a killed run that resumes, a batch that goes on past a broken dive, and bad
// input refused before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "benthic/core/project.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t StageRuns(const std::string& project) {
  return Project::Open(project).Db().ReadStageRuns().size();
}

// One 8-frame tank survey for the suite, and a pipeline config whose match section suits it.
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
    WriteTextFile(config_, "match:\n  pairs: sequential\n  overlap: 4\n");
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

  static ScratchDir* dir_;
  static std::string survey_, config_;
  ScratchDir scratch_;
};
ScratchDir* RunCli::dir_ = nullptr;
std::string RunCli::survey_, RunCli::config_;

TEST_F(RunCli, RunsTheStagesThenSkipsThemAndRerunsFromAChangedOption) {
  const std::string p = scratch_ / "p";
  const std::string gt = "--gt " + Quote(survey_ + "/gt/mesh.ply");
  CommandResult r = RunCommand(Run(p, "mvs", gt));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stage : {"init", "colour", "features", "match", "sfm", "mvs", "eval"}) {
    EXPECT_NE(r.err.find(std::string("run: ") + stage + " runs"), std::string::npos) << stage;
    const std::string log = ReadTextFile(p + "/logs/" + stage + ".log");
    EXPECT_NE(log.find("benthic-" + std::string(stage)), std::string::npos) << log;
    EXPECT_NE(log.find("== exit 0"), std::string::npos) << log;
  }
  // eval measured the furthest product, the dense cloud, against the true surface.
  std::ifstream in(p + "/eval/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_NE(m["model"].dump().find("fused.ply"), std::string::npos) << m["model"].dump();
  EXPECT_LT(m["model_to_gt"]["median"].get<double>(), 0.003) << m.dump(2);
  const std::string fused = Bytes(p + "/dense/fused.ply");
  ASSERT_FALSE(fused.empty());
  const std::size_t runs = StageRuns(p);

  // Nothing changed: every stage says it is up to date, nothing is recorded or rewritten.
  r = RunCommand(Run(p, "mvs", gt));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stage : {"init", "colour", "features", "match", "sfm", "mvs", "eval"}) {
    EXPECT_NE(r.err.find(std::string("run: ") + stage + " skipped: up to date"),
              std::string::npos) << stage << "\n" << r.err;
  }
  EXPECT_EQ(StageRuns(p), runs);
  EXPECT_TRUE(Bytes(p + "/dense/fused.ply") == fused);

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
           {"", "--until eval", "--until eval needs --gt"}}) {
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
}

}  // namespace
}  // namespace benthic
