// Every stage on a disk that fills up while it writes (issue 23, item 1): a real tmpfs holding
// the project, sized to what the stage found there plus a share of what it would write. The
// stage must fail as the machine's refusal (exit 1, the system's reason, never "internal
// error"), leave what the earlier stages made as it was, and, once there is room, finish on a
// rerun without --force with the same files as a run that never ran out of space, nothing left
// over. With no room at all the stage stops at its first write, the run's record in the
// database; with half, wherever the disk fills. Needs root (mounting a tmpfs); skips otherwise.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

struct StageCase {
  const char* name;  // also the snapshot's folder
  const char* tool;
  const char* extra;
};

// In pipeline order; each runs on what the one before it left.
const StageCase kStages[] = {
    {"colour", "benthic-colour", ""},
    {"features", "benthic-features", ""},
    {"match", "benthic-match", "--pairs sequential --overlap 4"},
    {"sfm", "benthic-sfm", ""},
    {"mvs", "benthic-mvs", ""},
    {"mesh", "benthic-mesh", ""},
    {"texture", "benthic-texture", ""},
    {"eval", "benthic-eval", ""},
};

// The database tables a stage fills, compared after the rerun with the reference's.
const char* kTables[] = {"images", "keypoints", "descriptors", "matches", "two_view_geometries"};

class FullDisk : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    project_ = *dir_ / "project";
    RunOk(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig highend "
          "--scale 0.25 --frames 8 --out " + Quote(survey_));
    RunOk(InitStereo(project_, survey_));
    Snapshot("init");
    for (const StageCase& s : kStages) {
      RunOk(Command(s));
      Snapshot(s.name);
    }
    fs::remove_all(project_);
    fs::create_directories(project_);
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::string Command(const StageCase& s) {
    if (std::string(s.tool) == "benthic-eval") {
      return Quote(Tool("benthic-eval")) + " --progress none --model " +
             Quote(project_ + "/texture/mesh.obj") + " --gt " + Quote(survey_ + "/gt/mesh.ply") +
             " --init poses --model-poses " + Quote(project_ + "/sparse/images.txt") +
             " --icp=false --out " + Quote(project_ + "/eval");
    }
    return Stage(s.tool, project_, s.extra);
  }
  static std::string SnapshotDir(const std::string& name) { return *dir_ / ("snapshots/" + name); }
  static void Snapshot(const std::string& name) {
    fs::create_directories(SnapshotDir(name));
    RunOk("cp -a " + Quote(project_) + "/. " + Quote(SnapshotDir(name)));
  }
  // Replaces what the (mounted) project folder holds with a snapshot's copy.
  static void Restore(const std::string& name) {
    for (const auto& entry : fs::directory_iterator(project_)) fs::remove_all(entry.path());
    RunOk("cp -a " + Quote(SnapshotDir(name)) + "/. " + Quote(project_));
  }
  static long long Count(const std::string& project, const std::string& table) {
    return Database::Open(DatabasePathOf(project)).CountRows(table);
  }

  static ScratchDir* dir_;
  static std::string survey_, project_;
};
ScratchDir* FullDisk::dir_ = nullptr;
std::string FullDisk::survey_, FullDisk::project_;

TEST_P(FullDisk, FailsPlainlyKeepsWhatWasThereAndARerunFinishes) {
  const StageCase& s = kStages[GetParam()];
  const std::string before = GetParam() == 0 ? "init" : kStages[GetParam() - 1].name;
  SmallFilesystem disk(project_, 1LL << 30);
  if (!disk.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root): skipping";
  Restore(s.name);
  const long long after_bytes = disk.UsedBytes();
  Restore(before);
  const long long before_bytes = disk.UsedBytes();
  ASSERT_GT(after_bytes, before_bytes) << s.name << " writes nothing to measure";
  const std::set<std::string> reference = FileNames(SnapshotDir(s.name));

  // Room for none of it, then for half of it.
  for (const double share : {0.0, 0.5}) {
    SCOPED_TRACE(std::string(s.name) + " with room for " + std::to_string(share) + " of it");
    Restore(before);
    const std::set<std::string> earlier = FileNames(project_);
    const long long room = static_cast<long long>(share * double(after_bytes - before_bytes));
    ASSERT_TRUE(disk.Resize(disk.UsedBytes() + room));
    const CommandResult full = RunCommand(Command(s));
    EXPECT_EQ(full.exit_code, 1) << full.err;
    // The system's reason: a file's write ("No space left on device") or SQLite's ("database
    // or disk is full"), whichever ran out first.
    EXPECT_TRUE(full.err.find("No space left on device") != std::string::npos ||
                full.err.find("database or disk is full") != std::string::npos)
        << full.err;
    EXPECT_NE(full.err.find(project_), std::string::npos) << "names no file: " << full.err;
    EXPECT_EQ(full.err.find("internal error"), std::string::npos) << full.err;
    for (const auto& name : earlier) {
      EXPECT_TRUE(fs::exists(project_ + "/" + name)) << name << " was lost";
    }

    ASSERT_TRUE(disk.Resize(1LL << 30));
    const CommandResult rerun = RunCommand(Command(s));
    ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
    EXPECT_EQ(FileNames(project_), reference);
    for (const char* table : kTables) {
      EXPECT_EQ(Count(project_, table), Count(SnapshotDir(s.name), table)) << table;
    }
    if (std::string(s.tool) != "benthic-eval") {
      const CommandResult status = RunCommand(Command(s) + " --status");
      EXPECT_NE(status.out.find("\"up_to_date\":true"), std::string::npos) << status.out;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryStage, FullDisk, ::testing::Range(0, int(std::size(kStages))),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(kStages[info.param].name);
                         });

}  // namespace
}  // namespace benthic
