#include "benthic/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>
#include <string>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::EnvironmentErrorMessage;
using testing::FileNames;
using testing::ReadTextFile;
using testing::ScratchDir;
using testing::WriteTextFile;



TEST(WriteFileAtomic, CreatesThenReplaces) {
  ScratchDir dir;
  const std::string path = dir / "out.txt";
  WriteFileAtomic(path, "first version");
  EXPECT_EQ(ReadTextFile(path), "first version");
  WriteFileAtomic(path, "second");
  EXPECT_EQ(ReadTextFile(path), "second");
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"out.txt"});
}

TEST(WriteFileAtomic, WritesBinaryAndEmptyContents) {
  ScratchDir dir;
  const std::string bytes("a\0b\xff", 4);
  WriteFileAtomic(dir / "bin", bytes);
  EXPECT_EQ(ReadTextFile(dir / "bin"), bytes);
  WriteFileAtomic(dir / "bin", "");
  EXPECT_TRUE(fs::exists(dir / "bin"));
  EXPECT_EQ(fs::file_size(dir / "bin"), 0u);
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"bin"});
}

TEST(WriteFileAtomic, MissingFolderNamesThePath) {
  ScratchDir dir;
  const std::string path = dir / "missing/out.txt";
  const std::string message = BadInputMessage([&] { WriteFileAtomic(path, "x"); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(WriteFileAtomic, FailedRenameLeavesNoTemporary) {
  ScratchDir dir;
  fs::create_directories(dir / "target/sub");  // a folder where the file should go
  const std::string message = BadInputMessage([&] { WriteFileAtomic(dir / "target", "x"); });
  EXPECT_NE(message.find(dir / "target"), std::string::npos) << message;
  EXPECT_EQ(FileNames(dir.Path()), (std::set<std::string>{"target", "target/sub"}));
}

TEST(WriteFileAtomic, FullDiskIsAnEnvironmentErrorAndKeepsTheOldFile) {
  ScratchDir dir;
  const std::string path = dir / "out.txt";
  WriteFileAtomic(path, "old");
  {
    testing::FileSizeLimit limit(1000);  // a write past 1000 bytes fails as on a full disk
    const std::string message =
        EnvironmentErrorMessage([&] { WriteFileAtomic(path, std::string(5000, 'x')); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("too large"), std::string::npos) << message;
  }
  EXPECT_EQ(ReadTextFile(path), "old");
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"out.txt"});
}

TEST(WriteFileAtomic, RealFullFileSystem) {
  ScratchDir dir;
  testing::SmallFilesystem small(dir / "small", 64 * 1024);
  if (!small.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root): skipping";
  const std::string path = dir / "small/out.bin";
  const std::string message =
      EnvironmentErrorMessage([&] { WriteFileAtomic(path, std::string(200 * 1024, 'x')); });
  EXPECT_NE(message.find("No space left"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir / "small"));
}

// `temporary` (from TemporaryPathFor) as another process with `pid` would have named it.
std::string AsIfFromProcess(const std::string& temporary, int pid) {
  const std::string own = "-" + std::to_string(::getpid()) + "-";
  const auto at = temporary.rfind(own);
  EXPECT_NE(at, std::string::npos) << temporary;
  return temporary.substr(0, at) + "-" + std::to_string(pid) + "-" +
         temporary.substr(at + own.size());
}

TEST(TemporaryPathFor, IsBesideTheTargetHiddenAndUnique) {
  ScratchDir dir;
  const std::string path = dir / "database.db";
  const std::string a = TemporaryPathFor(path), b = TemporaryPathFor(path);
  EXPECT_NE(a, b);
  EXPECT_EQ(fs::path(a).parent_path(), fs::path(path).parent_path());
  const std::string name = fs::path(a).filename().string();
  EXPECT_EQ(name.rfind(".database.", 0), 0u) << name;
  EXPECT_NE(name.find(".tmp-" + std::to_string(::getpid()) + "-"), std::string::npos) << name;
  EXPECT_NE(name, "database.db");
}

// The pid of a process that has ended.
pid_t DeadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

TEST(RemoveStaleTemporaries, RemovesOnlyDeadProcessesTemporariesOfThatFile) {
  ScratchDir dir;
  const std::string path = dir / "database.db";
  WriteTextFile(path, "keep");
  const std::string own = TemporaryPathFor(path);
  const std::string killed = AsIfFromProcess(TemporaryPathFor(path), DeadPid());
  const std::string live = AsIfFromProcess(TemporaryPathFor(path), getppid());
  WriteTextFile(own, "this process may still be writing it");
  WriteTextFile(live, "a running process may still be writing it");
  WriteTextFile(killed, "stale of a killed process");
  WriteTextFile(killed + "-journal", "its SQLite journal");
  const std::string other = TemporaryPathFor(dir / "other.db");
  WriteTextFile(other, "another file's temporary");
  WriteTextFile(dir / ".database.db", "not a temporary");
  WriteTextFile(dir / "database.db.bak", "not a temporary");
  WriteTextFile(dir / "notes.txt", "unrelated");
  RemoveStaleTemporaries(path);
  EXPECT_FALSE(fs::exists(killed));
  EXPECT_FALSE(fs::exists(killed + "-journal"));
  EXPECT_EQ(FileNames(dir.Path()),
            (std::set<std::string>{"database.db", fs::path(own).filename().string(),
                                   fs::path(live).filename().string(),
                                   fs::path(other).filename().string(), ".database.db",
                                   "database.db.bak", "notes.txt"}));
  EXPECT_EQ(ReadTextFile(path), "keep");
}

TEST(RemoveStaleTemporariesIn, RemovesDeadProcessesTemporariesBelowAFolder) {
  ScratchDir dir;
  const std::string ours = TemporaryPathFor(dir / "images/colour/left/0001.png");
  const pid_t gone = DeadPid();
  const std::string dead = AsIfFromProcess(ours, gone);
  const std::string live = AsIfFromProcess(TemporaryPathFor(dir / "a.db"), ::getppid());
  for (const std::string& path : {ours, dead, live, dir / "images/colour/left/0001.png",
                                  dir / "notes.tmp-999999-0.txt", dir / ".sparse.tmp-999999"}) {
    WriteTextFile(path, "x");
  }
  EXPECT_EQ(RemoveStaleTemporariesIn(dir.Path()), 1);
  EXPECT_FALSE(fs::exists(dead));
  for (const std::string& path : {ours, live, dir / "images/colour/left/0001.png",
                                  dir / "notes.tmp-999999-0.txt", dir / ".sparse.tmp-999999"}) {
    EXPECT_TRUE(fs::exists(path)) << path;
  }
  EXPECT_EQ(RemoveStaleTemporariesIn(dir / "missing"), 0);
}

TEST(StagingFolder, ReplacesTheFolderWholeAndClearsDeadProcessesLeftovers) {
  ScratchDir dir;
  const std::string out = dir / "texture";
  WriteTextFile(out + "/old.txt", "the previous run's");
  const std::string dead = dir / (".texture.partial-" + std::to_string(DeadPid()));
  const std::string live = dir / (".texture.partial-" + std::to_string(getppid()));
  WriteTextFile(dead + "/half.txt", "a killed run's");
  WriteTextFile(live + "/half.txt", "a running process's");
  const std::string staging = StagingFolderFor(out);
  EXPECT_EQ(staging, dir / (".texture.partial-" + std::to_string(getpid())));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  WriteTextFile(staging + "/new.txt", "this run's");
  EXPECT_EQ(ReadTextFile(out + "/old.txt"), "the previous run's");  // untouched until put in place
  PutFolderInPlace(staging, out);
  EXPECT_EQ(FileNames(out), std::set<std::string>{"new.txt"});
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(FileNames(dir.Path()).count("texture"), 1u);
  for (const std::string& name : FileNames(dir.Path())) {
    EXPECT_EQ(name.find(".texture.old-"), std::string::npos) << name;
  }
  // Into a place where nothing was: a rename.
  const std::string fresh = StagingFolderFor(dir / "survey");
  WriteTextFile(fresh + "/a.txt", "a");
  PutFolderInPlace(fresh, dir / "survey");
  EXPECT_EQ(ReadTextFile(dir / "survey/a.txt"), "a");
}

// A run killed between PutFolderInPlace's two renames left the previous folder moved aside and
// none in its place: the next run puts it back; beside a folder in place it is removed.
TEST(StagingFolder, AKilledRunsMovedAsideFolderIsPutBackOrRemoved) {
  ScratchDir dir;
  const std::string out = dir / "texture";
  const std::string aside = dir / (".texture.old-" + std::to_string(DeadPid()));
  WriteTextFile(aside + "/mesh.obj", "the previous run's");
  StagingFolderFor(out);
  EXPECT_EQ(ReadTextFile(out + "/mesh.obj"), "the previous run's");
  EXPECT_FALSE(fs::exists(aside));
  WriteTextFile(aside + "/mesh.obj", "an older run's");
  StagingFolderFor(out);
  EXPECT_FALSE(fs::exists(aside));
  EXPECT_EQ(ReadTextFile(out + "/mesh.obj"), "the previous run's");
  const std::string live = dir / (".texture.old-" + std::to_string(getppid()));
  WriteTextFile(live + "/mesh.obj", "a running process's");
  StagingFolderFor(out);
  EXPECT_TRUE(fs::exists(live));
}

TEST(RemoveStaleTemporaries, MissingFolderIsNoError) {
  ScratchDir dir;
  EXPECT_NO_THROW(RemoveStaleTemporaries(dir / "absent/database.db"));
}

TEST(CheckDirectoryCanBeWritten, ParentIsAFile) {
  ScratchDir dir;
  WriteTextFile(dir / "file", "x");
  const std::string target = dir / "file/sub";
  const std::string message = BadInputMessage([&] { CheckDirectoryCanBeWritten(target); });
  EXPECT_NE(message.find(target), std::string::npos) << message;
}

TEST(CheckDirectoryCanBeWritten, ExistingFileIsNotAFolder) {
  ScratchDir dir;
  WriteTextFile(dir / "file", "x");
  EXPECT_THROW(CheckDirectoryCanBeWritten(dir / "file"), BadInput);
}

TEST(CheckDirectoryCanBeWritten, NewNestedPathIsOkAndCreatesNothing) {
  ScratchDir dir;
  EXPECT_NO_THROW(CheckDirectoryCanBeWritten(dir / "a/b/c"));
  EXPECT_NO_THROW(CheckDirectoryCanBeWritten(dir.Path()));
  EXPECT_TRUE(FileNames(dir.Path()).empty());
}

}  // namespace
}  // namespace benthic
