#include "benthic/core/project.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>
#include <string>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::FileNames;
using testing::ScratchDir;
using testing::WriteTextFile;



// Writes a committed project whose only image is `image_name`.
void MakeProject(const std::string& dir, const std::string& image_name) {
  PendingDatabase pending(dir);
  pending.Db().SetMeta("image_root", "/images");
  pending.Db().SetMeta("mode", "mono");
  CameraRow camera;
  camera.model_id = 1;
  camera.width = 10;
  camera.height = 10;
  camera.params = {10, 10, 5, 5};
  const CameraId id = pending.Db().AddCamera(camera);
  pending.Db().AddImage({ImageId(), image_name, id});
  pending.Commit();
}

std::string OnlyImageName(const std::string& dir) {
  Project project = Project::Open(dir);
  const auto images = project.Db().ReadImages();
  return images.size() == 1 ? images[0].name : "<" + std::to_string(images.size()) + " images>";
}

TEST(Project, DatabasePathOf) {
  EXPECT_EQ(DatabasePathOf("/a/b"), "/a/b/database.db");
  EXPECT_EQ(fs::path(DatabasePathOf("rel")).filename(), "database.db");
}

TEST(Project, OpenMissingDirNamesIt) {
  ScratchDir dir;
  const std::string project = dir / "absent";
  const std::string message = BadInputMessage([&] { Project::Open(project); });
  EXPECT_NE(message.find(project), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(project));
}

TEST(Project, OpenDirWithoutDatabaseNamesIt) {
  ScratchDir dir;
  const std::string message = BadInputMessage([&] { Project::Open(dir.Path()); });
  EXPECT_NE(message.find(dir.Path()), std::string::npos) << message;
  EXPECT_NE(message.find("database.db"), std::string::npos) << message;
  EXPECT_FALSE(ProjectExists(dir.Path()));
}

TEST(Project, OpenReadsMetaAndImagePaths) {
  ScratchDir dir;
  MakeProject(dir.Path(), "sub/a.jpg");
  ASSERT_TRUE(ProjectExists(dir.Path()));
  Project project = Project::Open(dir.Path());
  EXPECT_EQ(project.Dir(), dir.Path());
  EXPECT_EQ(project.ImageRoot(), "/images");
  EXPECT_EQ(project.Mode(), "mono");
  EXPECT_EQ(project.ImagePath(project.Db().ReadImages().at(0)), "/images/sub/a.jpg");
}

TEST(Project, MissingImageRootIsBadInput) {
  ScratchDir dir;
  {
    PendingDatabase pending(dir.Path());
    pending.Commit();
  }
  Project project = Project::Open(dir.Path());
  EXPECT_THROW(project.ImageRoot(), BadInput);
  EXPECT_EQ(project.Mode(), "mono");
}

TEST(PendingDatabase, DatabaseAppearsOnlyAtCommit) {
  ScratchDir dir;
  const std::string final_path = DatabasePathOf(dir.Path());
  PendingDatabase pending(dir.Path());
  pending.Db().SetMeta("image_root", "/somewhere");
  EXPECT_FALSE(fs::exists(final_path));
  EXPECT_EQ(FileNames(dir.Path()).size(), 1u);  // the temporary
  pending.Commit();
  EXPECT_TRUE(fs::exists(final_path));
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"database.db"});
  Project project = Project::Open(dir.Path());
  EXPECT_EQ(project.ImageRoot(), "/somewhere");
  EXPECT_EQ(project.Db().FormatVersion(), kDatabaseFormatVersion);
}

TEST(PendingDatabase, DestroyedWithoutCommitLeavesNothing) {
  ScratchDir dir;
  {
    PendingDatabase pending(dir.Path());
    pending.Db().SetMeta("image_root", "/somewhere");
    pending.Db().Execute("BEGIN");
    pending.Db().SetMeta("mode", "stereo");  // a transaction open: a journal file exists
  }
  EXPECT_TRUE(FileNames(dir.Path()).empty());
  EXPECT_FALSE(ProjectExists(dir.Path()));
}

TEST(PendingDatabase, RemovesStaleTemporariesOfKilledRuns) {
  ScratchDir dir;
  // A temporary as a killed process (pid 99999) would have left it.
  const std::string own = "-" + std::to_string(::getpid()) + "-";
  std::string killed = TemporaryPathFor(DatabasePathOf(dir.Path()));
  killed.replace(killed.rfind(own), own.size(), "-99999-");
  WriteTextFile(killed, "left by a killed run");
  WriteTextFile(killed + "-journal", "left by a killed run");
  {
    PendingDatabase pending(dir.Path());
    pending.Commit();
  }
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"database.db"});
}

TEST(PendingDatabase, SecondReplacesFirstOnlyAtCommit) {
  ScratchDir dir;
  MakeProject(dir.Path(), "old.jpg");
  ASSERT_EQ(OnlyImageName(dir.Path()), "old.jpg");

  PendingDatabase second(dir.Path());
  CameraRow camera;
  camera.model_id = 1;
  camera.width = 10;
  camera.height = 10;
  camera.params = {10, 10, 5, 5};
  second.Db().AddImage({ImageId(), "new.jpg", second.Db().AddCamera(camera)});
  EXPECT_EQ(OnlyImageName(dir.Path()), "old.jpg");  // the old project is intact until Commit
  second.Commit();
  EXPECT_EQ(OnlyImageName(dir.Path()), "new.jpg");
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"database.db"});
}

TEST(PendingDatabase, TwoAtOnceBothCommit) {
  ScratchDir dir;
  PendingDatabase first(dir.Path());
  first.Db().SetMeta("image_root", "/first");
  PendingDatabase second(dir.Path());  // must not delete the first's live temporary
  second.Db().SetMeta("image_root", "/second");
  EXPECT_NO_THROW(first.Commit());
  EXPECT_EQ(Project::Open(dir.Path()).ImageRoot(), "/first");
  EXPECT_NO_THROW(second.Commit());
  EXPECT_EQ(Project::Open(dir.Path()).ImageRoot(), "/second");
}

TEST(PendingDatabase, UncommittedSecondKeepsTheFirst) {
  ScratchDir dir;
  MakeProject(dir.Path(), "old.jpg");
  { PendingDatabase second(dir.Path()); }
  EXPECT_EQ(OnlyImageName(dir.Path()), "old.jpg");
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{"database.db"});
}

TEST(PendingDatabase, AStaleJournalOfTheOldDatabaseIsNotReplayedIntoTheNewOne) {
  ScratchDir dir;
  const std::string db_path = DatabasePathOf(dir.Path());
  {
    PendingDatabase first(dir.Path());
    first.Db().SetMeta("generation", "old");
    first.Commit();
  }
  // A writer of the old database killed mid-transaction leaves a hot journal: keep a copy of
  // the journal while the transaction is open, then put it back after the connection is gone.
  {
    Database old = Database::Open(db_path);
    old.Execute("PRAGMA journal_mode = DELETE");
    old.Execute("BEGIN IMMEDIATE");
    old.SetMeta("generation", "half-written");
    old.Execute("PRAGMA cache_size = 0");  // push the change to the file, so the journal is hot
    for (int i = 0; i < 300; ++i) old.SetMeta("filler-" + std::to_string(i), std::string(500, 'x'));
    ASSERT_TRUE(fs::exists(db_path + "-journal"));
    fs::copy_file(db_path + "-journal", dir / "saved-journal");
    old.Execute("ROLLBACK");
  }
  fs::copy_file(dir / "saved-journal", db_path + "-journal", fs::copy_options::overwrite_existing);
  {
    PendingDatabase second(dir.Path());
    second.Db().SetMeta("generation", "new");
    second.Commit();
  }
  EXPECT_FALSE(fs::exists(db_path + "-journal"));
  Database db = Database::Open(db_path);
  EXPECT_EQ(db.IntegrityCheck(), "ok");
  EXPECT_EQ(db.Meta("generation"), "new");
}

}  // namespace
}  // namespace benthic
