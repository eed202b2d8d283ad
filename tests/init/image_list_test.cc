#include "benthic/init/image_list.h"

#include <gtest/gtest.h>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;
using testing::WriteTextFile;

TEST(ImageList, FolderTakesImageExtensionsSortedByName) {
  ScratchDir dir;
  for (const char* name : {"b.JPG", "a.png", "c.tif", "notes.txt", "d.jpeg"}) {
    WriteTextFile(dir / ("shots/" + std::string(name)), "x");
  }
  const auto list = ListImages(dir / "shots", "--left");
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0], dir / "shots/a.png");
  EXPECT_EQ(list[1], dir / "shots/b.JPG");
  EXPECT_EQ(list[3], dir / "shots/d.jpeg");
}

TEST(ImageList, GlobInTheFileName) {
  ScratchDir dir;
  for (const char* name : {"left1.jpg", "left2.jpg", "right1.jpg", "left3.txt"}) {
    WriteTextFile(dir / name, "x");
  }
  const auto list = ListImages(dir / "left*.jpg", "--left");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1], dir / "left2.jpg");
  // A glob takes every match, whatever its extension; probing judges it later.
  EXPECT_EQ(ListImages(dir / "left*", "--left").size(), 3u);
}

TEST(ImageList, EmptyOrMissingIsBadInputNamingIt) {
  ScratchDir dir;
  WriteTextFile(dir / "empty/readme.txt", "x");
  for (const std::string& spec : {dir / "empty", dir / "missing", dir / "empty/*.jpg"}) {
    try {
      ListImages(spec, "--right");
      FAIL() << spec;
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--right"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ListImages(dir / "*/x.jpg", "--left"), BadInput);
}

TEST(ImageList, CommonRootAndRelativeNames) {
  const std::vector<std::string> paths = {"/data/dive/cam0/a.png", "/data/dive/cam1/a.png",
                                          "/data/dive/cam0/b.png"};
  EXPECT_EQ(CommonRoot(paths), "/data/dive");
  EXPECT_EQ(RelativeName(paths[1], "/data/dive"), "cam1/a.png");
  EXPECT_EQ(CommonRoot({"/data/x/a.png", "/data/x/b.png"}), "/data/x");
  EXPECT_EQ(CommonRoot({"/a/x.png", "/b/y.png"}), "/");
}

}  // namespace
}  // namespace benthic
