// benthic-init killed with SIGKILL at many points: the project folder must always hold either
// no database or a complete, valid one, and a rerun must finish the job.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "benthic/core/project_lock.h"
#include "survey.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

constexpr int kFrames = 150;

// The project is either absent or complete with `frames` frames.
void ExpectAbsentOrComplete(const std::string& project, std::size_t frames) {
  const std::string db_path = DatabasePathOf(project);
  if (!fs::exists(db_path)) return;
  Database db = Database::Open(db_path);
  EXPECT_EQ(db.IntegrityCheck(), "ok");
  EXPECT_EQ(db.ReadFrames().size(), frames);
  EXPECT_EQ(db.ReadImages().size(), 2 * frames);
  ASSERT_EQ(db.ReadStageRuns().size(), 1u);
  EXPECT_EQ(db.ReadStageRuns()[0].outcome, "success");
}

TEST(InitKill, KilledAtAnyPointLeavesNoPartialProject) {
  ScratchDir dir;
  const std::string survey = dir / "survey", project = dir / "project";
  WriteSurveyImages(survey, {.frames = kFrames, .width = 160, .height = 120});
  WriteTextFile(dir / "calib.yml", CalibrationYaml({.width = 160, .height = 120}));
  const std::vector<std::string> args = {Tool("benthic-init"), "--project", project, "--left",
                                         survey + "/cam0", "--right", survey + "/cam1",
                                         "--calibration", dir / "calib.yml", "--verify", "full",
                                         "--progress", "none", "--force", "--threads", "1"};
  // How long a whole run takes here, to spread the kill times over it.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(RunCommand(Quote(args[0]) + " --project " + Quote(dir / "timing") + " --left " +
                Quote(survey + "/cam0") + " --right " + Quote(survey + "/cam1") +
                " --calibration " + Quote(dir / "calib.yml") + " --verify full --threads 1")
                .exit_code,
            0);
  const auto full = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::steady_clock::now() - start);

  int killed = 0;
  constexpr int kKills = 12;
  for (int i = 0; i < kKills; ++i) {
    const auto delay = std::chrono::microseconds(full.count() * (2 * i + 1) / (2 * kKills));
    killed += RunAndKill(args, delay);
    SCOPED_TRACE("kill " + std::to_string(i));
    ExpectAbsentOrComplete(project, kFrames);
  }
  EXPECT_GE(killed, kKills / 2) << "most runs should have been killed mid-way";

  // A rerun completes the project and cleans up what the killed runs left.
  const CommandResult rerun = RunCommand(Quote(args[0]) + " --project " + Quote(project) + " --left " +
                                  Quote(survey + "/cam0") + " --right " +
                                  Quote(survey + "/cam1") + " --calibration " +
                                  Quote(dir / "calib.yml") + " --force --progress none");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  ExpectAbsentOrComplete(project, kFrames);
  ASSERT_TRUE(fs::exists(DatabasePathOf(project)));
  for (const auto& entry : fs::directory_iterator(project)) {  // and the project's lock file
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "database.db" || name == kProjectLockFileName) << "left behind: " << name;
  }
}

TEST(InitKill, KilledForceRunKeepsThePreviousProject) {
  ScratchDir dir;
  const std::string survey = dir / "survey", project = dir / "project";
  WriteSurveyImages(survey, {.frames = kFrames, .width = 160, .height = 120});
  WriteTextFile(dir / "calib.yml", CalibrationYaml({.width = 160, .height = 120}));
  const std::string base = Quote(Tool("benthic-init")) + " --project " + Quote(project) +
                           " --left " + Quote(survey + "/cam0") + " --right " +
                           Quote(survey + "/cam1") + " --calibration " +
                           Quote(dir / "calib.yml") + " --progress none";
  ASSERT_EQ(RunCommand(base + " --drop-unpaired").exit_code, 0);
  const std::string before = ReadTextFile(DatabasePathOf(project));
  const std::vector<std::string> args = {Tool("benthic-init"), "--project", project, "--left",
                                         survey + "/cam0", "--right", survey + "/cam1",
                                         "--calibration", dir / "calib.yml", "--verify", "full",
                                         "--force", "--threads", "1", "--progress", "none"};
  for (int delay_ms : {5, 20, 60, 150}) {
    RunAndKill(args, std::chrono::milliseconds(delay_ms));
    const std::string now = ReadTextFile(DatabasePathOf(project));
    // Either the old database, untouched, or a complete new one.
    if (now != before) ExpectAbsentOrComplete(project, kFrames);
  }
}

}  // namespace
}  // namespace benthic
