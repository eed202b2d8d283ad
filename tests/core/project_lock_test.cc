// The project's lock: one holder at a time, named to the next; a new project's folder made for
// the lock goes again when the run leaves it empty.
#include "benthic/core/project_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::ScratchDir;

TEST(ProjectLock, ASecondHolderIsRefusedWithTheFirstsName) {
  ScratchDir dir;
  std::optional<ProjectLock> first;
  first.emplace(dir.Path(), "benthic-sfm", false);
  const std::string message = BadInputMessage([&] { ProjectLock second(dir.Path(), "benthic-match", false); });
  EXPECT_NE(message.find(dir.Path() + ": the project is in use by benthic-sfm pid " +
                         std::to_string(::getpid()) + " since "),
            std::string::npos)
      << message;
  first.reset();
  ProjectLock third(dir.Path(), "benthic-match", false);  // released: free again
  EXPECT_TRUE(fs::exists(dir / kProjectLockFileName));
}

// benthic-run holds its own lock while each stage it starts takes the project's; a second
// benthic-run is refused by the first's.
TEST(ProjectLock, TheRunsLockLeavesTheProjectsLockToItsStages) {
  ScratchDir dir;
  ProjectLock run(dir.Path(), "benthic-run", false, kRunLockFileName);
  { ProjectLock stage(dir.Path(), "benthic-sfm", false); }
  const std::string message = BadInputMessage(
      [&] { ProjectLock second(dir.Path(), "benthic-run", false, kRunLockFileName); });
  EXPECT_NE(message.find("in use by benthic-run pid"), std::string::npos) << message;
  EXPECT_NE(message.find(kRunLockFileName), std::string::npos) << message;
}

TEST(ProjectLock, MissingFolderIsMadeOnlyToCreateAndRemovedWhenLeftEmpty) {
  ScratchDir dir;
  { ProjectLock none(dir / "p", "benthic-sfm", false); }
  EXPECT_FALSE(fs::exists(dir / "p"));
  {
    ProjectLock init(dir / "p", "benthic-init", true);
    EXPECT_TRUE(fs::exists(dir / (std::string("p/") + kProjectLockFileName)));
  }
  EXPECT_FALSE(fs::exists(dir / "p"));  // a failed benthic-init leaves no empty project folder
  {
    ProjectLock init(dir / "p", "benthic-init", true);
    testing::WriteTextFile(dir / "p/database.db", "x");
  }
  EXPECT_TRUE(fs::exists(dir / "p/database.db"));
  // A path through a file is bad input, named.
  testing::WriteTextFile(dir / "file", "x");
  EXPECT_NE(BadInputMessage([&] { ProjectLock bad(dir / "file/p", "benthic-init", true); })
                .find("not a directory"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
