#include "benthic/core/atomic_file.h"

#include <gtest/gtest.h>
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

using testing::ReadTextFile;
using testing::ScratchDir;
using testing::WriteTextFile;

std::set<std::string> FileNames(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    names.insert(fs::relative(entry.path(), dir).string());
  }
  return names;
}

std::string BadInputMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const BadInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "no BadInput";
  return "";
}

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

TEST(TemporaryPathFor, IsBesideTheTargetAndUnique) {
  ScratchDir dir;
  const std::string path = dir / "database.db";
  const std::string a = TemporaryPathFor(path), b = TemporaryPathFor(path);
  EXPECT_NE(a, b);
  EXPECT_EQ(fs::path(a).parent_path(), fs::path(path).parent_path());
  const std::string prefix = ".database.db.tmp-" + std::to_string(::getpid()) + "-";
  EXPECT_EQ(fs::path(a).filename().string().rfind(prefix, 0), 0u) << a;
}

TEST(RemoveStaleTemporaries, RemovesOnlyThatFilesTemporaries) {
  ScratchDir dir;
  const std::string path = dir / "database.db";
  WriteTextFile(path, "keep");
  WriteTextFile(TemporaryPathFor(path), "stale");
  WriteTextFile(dir / ".database.db.tmp-99999-3", "stale of another process");
  WriteTextFile(dir / ".other.db.tmp-1-0", "another file's temporary");
  WriteTextFile(dir / "database.db.tmp-1-0", "no leading dot");
  WriteTextFile(dir / ".database.db", "not a temporary");
  WriteTextFile(dir / "notes.txt", "unrelated");
  RemoveStaleTemporaries(path);
  EXPECT_EQ(FileNames(dir.Path()),
            (std::set<std::string>{"database.db", ".other.db.tmp-1-0", "database.db.tmp-1-0",
                                   ".database.db", "notes.txt"}));
  EXPECT_EQ(ReadTextFile(path), "keep");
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
