// --status and its in-process form: a stage's last run judged by its options, inputs digest and
// output, resuming after a killed run, and arguments refused as the tool refuses them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "benthic/core/database.h"
#include "benthic/core/error.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/core/tool.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::ScratchDir;
using testing::WriteTextFile;

struct StageOptions {
  int count = 3;
  std::string method = "fast";

  void Register(OptionRegistry& r) {
    r.Add("count", &count, "how many").AtLeast(0);
    r.AddChoice("method", &method, {"fast", "slow"}, "which method");
  }
  void Check() const {
    if (count == 7) throw BadInput("--count 7 is unlucky");
  }
};

// A stage whose inputs digest is `digest` and whose output is <project>/out.txt.
class ToolStatus : public ::testing::Test {
 protected:
  void SetUp() override {
    PendingDatabase pending(dir_.Path());
    pending.Db().SetMeta("image_root", "/images");
    pending.Db().SetMeta("mode", "mono");
    pending.Commit();
    info_.inputs_digest = [this](const Project&) { return digest_; };
    info_.missing_output = [](const Project& p) { return FirstMissingFile(p, {"out.txt"}); };
  }

  StageStatus Status(std::vector<std::string> args) {
    args.insert(args.begin(), {"--project", dir_.Path()});
    StageOptions options;
    return StatusOfArguments(args, info_, options);
  }

  // Records a run of the stage with `args`, as RunTool would: "success" or killed ("running").
  void Record(std::vector<std::string> args, bool finish) {
    args.insert(args.begin(), {"--project", dir_.Path()});
    StageOptions options;
    OptionRegistry registry;
    CommonOptions common;
    RegisterTool(registry, common, info_, options);
    RunInfo run{info_.stage, "2026-12-17T00:00:00Z",
                ParseToolArguments(args, info_, registry, common, [] {})};
    Project project = Project::Open(dir_.Path());
    if (finish) {
      RecordStageRun(project.Db(), run, digest_, [](StageRunId) { return std::string("done"); });
      WriteTextFile(dir_ / "out.txt", "output");
    } else {
      StageRunRow row = CompletedStageRun(run, digest_, "");
      row.outcome = "running";
      row.ended_at.clear();
      project.Db().BeginStageRun(row);
    }
  }

  ScratchDir dir_;
  std::string digest_ = "d1";
  ToolInfo info_{"benthic-test", "test", "Runs nothing, for the tests."};
};

TEST_F(ToolStatus, UpToDateOnlyWhileOptionsInputsAndOutputStand) {
  EXPECT_FALSE(Status({}).up_to_date);
  EXPECT_EQ(Status({}).reason, "it has not run successfully in this project");
  Record({"--count", "4"}, true);
  EXPECT_TRUE(Status({"--count", "4"}).up_to_date) << Status({"--count", "4"}).reason;
  // The common options do not count; a stage option does.
  EXPECT_TRUE(Status({"--count", "4", "--threads", "1", "--progress", "none"}).up_to_date);
  EXPECT_EQ(Status({"--count", "5"}).reason, "its options differ from the last run's");
  digest_ = "d2";
  EXPECT_EQ(Status({"--count", "4"}).reason, "its inputs changed since the last run");
  digest_ = "d1";
  std::filesystem::remove(dir_ / "out.txt");
  EXPECT_EQ(Status({"--count", "4"}).reason, "its output is missing: " + dir_ / "out.txt");
}

TEST_F(ToolStatus, AKilledRunWithTheSameWorkResumes) {
  Record({"--count", "4"}, false);
  const StageStatus same = Status({"--count", "4"});
  EXPECT_FALSE(same.up_to_date);
  EXPECT_TRUE(same.resumable);
  EXPECT_NE(same.reason.find("stopped before the end and resumes"), std::string::npos);
  EXPECT_FALSE(Status({"--count", "5"}).resumable);
  digest_ = "d2";
  EXPECT_FALSE(Status({"--count", "4"}).resumable);
}

TEST_F(ToolStatus, ArgumentsAreRefusedAsTheToolRefusesThem) {
  EXPECT_NE(BadInputMessage([&] { Status({"--no-such-flag"}); }).find("benthic-test"),
            std::string::npos);
  EXPECT_NE(BadInputMessage([&] { Status({"--method", "slower"}); }).find("--method"),
            std::string::npos);
  EXPECT_NE(BadInputMessage([&] { Status({"--count", "-1"}); }).find("--count"),
            std::string::npos);
  EXPECT_EQ(BadInputMessage([&] { Status({"--count", "7"}); }), "--count 7 is unlucky");
  const std::string config = dir_ / "c.yaml";
  WriteTextFile(config, "test:\n  colour: red\n");
  EXPECT_NE(BadInputMessage([&] { Status({"--config", config}); }).find("unknown key 'colour'"),
            std::string::npos);
}

TEST_F(ToolStatus, NoProjectAndNoRecordAreSaidPlainly) {
  StageOptions options;
  EXPECT_EQ(StatusOfArguments({"--project", dir_ / "elsewhere"}, info_, options).reason,
            "there is no project in " + dir_ / "elsewhere");
  ToolInfo plain{"benthic-plain", "plain", "Keeps no record."};
  EXPECT_EQ(StatusOfArguments({"--project", dir_.Path()}, plain, options).reason,
            "this tool keeps no record of its runs");
  EXPECT_EQ(StageStatusJson("test", {true, false, "up to date"}),
            R"({"reason":"up to date","resumable":false,"stage":"test","up_to_date":true})");
}

}  // namespace
}  // namespace benthic
