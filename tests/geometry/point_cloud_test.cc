// Point clouds: every property round trips through PLY, the visibility file matches COLMAP's
// layout byte for byte, and bad files are refused naming the file.
#include "benthic/geometry/point_cloud.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "benthic/geometry/ply.h"
#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::BadInputMessage;
using testing::ScratchDir;
using testing::WriteTextFile;

PointCloud MakeCloud(int n) {
  PointCloud c;
  for (int i = 0; i < n; ++i) {
    c.positions.emplace_back(0.25 * i, -0.5 * i, 1.0 + 0.125 * i);  // exact in float
    c.normals.push_back(Eigen::Vector3f(i, 1, 2).normalized());
    c.colours.emplace_back(i / 255.f, 1.f, 0.f);
    c.scales.push_back(0.001f * (i + 1));
    c.confidences.push_back(0.5f + i);
    const std::vector<std::uint32_t> views(i % 3, static_cast<std::uint32_t>(i));
    c.AddViews(views);
  }
  return c;
}

TEST(PointCloud, EveryPropertyRoundTrips) {
  ScratchDir dir;
  const PointCloud c = MakeCloud(20);
  WritePointCloud(dir / "c.ply", c, {"fused by a test"});
  const PointCloud r = ReadPointCloud(dir / "c.ply");
  EXPECT_EQ(r.positions, c.positions);
  EXPECT_EQ(r.normals, c.normals);
  ASSERT_EQ(r.colours.size(), c.colours.size());
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_FLOAT_EQ(r.colours[i].x(), c.colours[i].x());
  EXPECT_EQ(r.scales, c.scales);
  EXPECT_EQ(r.confidences, c.confidences);
  EXPECT_FALSE(r.HasViews());  // views live in the visibility file
  EXPECT_THAT(ReadPly(dir / "c.ply").comments, ElementsAre("fused by a test"));
}

TEST(PointCloud, OnlyThePropertiesItHasAreWritten) {
  ScratchDir dir;
  PointCloud c;
  c.positions = {{1, 2, 3}};
  WritePointCloud(dir / "p.ply", c);
  const PlyData ply = ReadPly(dir / "p.ply");
  ASSERT_EQ(ply.elements.size(), 1u);
  EXPECT_EQ(ply.elements[0].properties.size(), 3u);
  const PointCloud r = ReadPointCloud(dir / "p.ply");
  EXPECT_FALSE(r.HasNormals() || r.HasColours() || r.HasScales() || r.HasConfidences());
}

TEST(PointCloud, ReadsMveScaleNameAndFloatColours) {
  ScratchDir dir;
  WriteTextFile(dir / "m.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\n"
                               "property double y\nproperty double z\nproperty float value\n"
                               "property float red\nproperty float green\nproperty float blue\n"
                               "end_header\n1 2 3 0.02 0.5 0.25 1\n");
  const PointCloud r = ReadPointCloud(dir / "m.ply");
  EXPECT_THAT(r.scales, ElementsAre(0.02f));
  EXPECT_EQ(r.colours[0], Eigen::Vector3f(0.5f, 0.25f, 1.f));
}

TEST(PointCloud, VisibilityFileIsColmapsLayout) {
  ScratchDir dir;
  PointCloud c;
  c.positions = {{0, 0, 0}, {1, 1, 1}};
  c.AddViews(std::vector<std::uint32_t>{3, 7});
  c.AddViews(std::vector<std::uint32_t>{});
  WriteVisibility(dir / "c.ply.vis", c);
  // uint64 2 | uint32 2, 3, 7 | uint32 0
  const std::string expected("\x02\0\0\0\0\0\0\0\x02\0\0\0\x03\0\0\0\x07\0\0\0\0\0\0\0", 24);
  EXPECT_EQ(testing::ReadTextFile(dir / "c.ply.vis"), expected);
  PointCloud r;
  r.positions = c.positions;
  ReadVisibility(dir / "c.ply.vis", r);
  EXPECT_THAT(r.Views(0), ElementsAre(3u, 7u));
  EXPECT_TRUE(r.Views(1).empty());
}

TEST(PointCloud, BadVisibilityFilesAreRefusedNamingTheFile) {
  ScratchDir dir;
  const PointCloud c = MakeCloud(4);
  WriteVisibility(dir / "v.vis", c);
  const std::string good = testing::ReadTextFile(dir / "v.vis");
  WriteTextFile(dir / "short.vis", good.substr(0, good.size() - 2));
  WriteTextFile(dir / "long.vis", good + "xx");
  PointCloud other;
  other.positions.resize(3);
  PointCloud same;
  same.positions.resize(4);
  EXPECT_THAT(BadInputMessage([&] { ReadVisibility(dir / "v.vis", other); }),
              AllOf(HasSubstr("v.vis"), HasSubstr("4 points, but the cloud has 3")));
  EXPECT_THAT(BadInputMessage([&] { ReadVisibility(dir / "short.vis", same); }),
              AllOf(HasSubstr("short.vis"), HasSubstr("ends early")));
  EXPECT_THAT(BadInputMessage([&] { ReadVisibility(dir / "long.vis", same); }),
              AllOf(HasSubstr("long.vis"), HasSubstr("after the last point")));
  EXPECT_THAT(BadInputMessage([&] { ReadVisibility(dir / "none.vis", same); }), HasSubstr("none.vis"));
}

// A point that no image sees, first in the file (the sanitizer build caught a copy of nothing
// into a vector without storage): read back as it was written.
TEST(PointCloud, VisibilityOfPointsSeenByNoImageRoundTrips) {
  ScratchDir dir;
  PointCloud c;
  c.positions.resize(3);
  const std::uint32_t views[] = {4, 7};
  c.AddViews({});
  c.AddViews(views);
  c.AddViews({});
  WriteVisibility(dir / "v.vis", c);
  PointCloud back;
  back.positions.resize(3);
  ReadVisibility(dir / "v.vis", back);
  EXPECT_EQ(back.view_offsets, (std::vector<std::uint32_t>{0, 0, 2, 2}));
  EXPECT_EQ(back.view_indices, (std::vector<std::uint32_t>{4, 7}));
}

TEST(PointCloud, BadCloudsAreRefusedNamingTheFile) {
  ScratchDir dir;
  WriteTextFile(dir / "nan.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                 "property float y\nproperty float z\nend_header\n0 0 0\n1 nan 0\n");
  WriteTextFile(dir / "noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                   "end_header\n0\n");
  WriteTextFile(dir / "novertex.ply", "ply\nformat ascii 1.0\nelement face 0\n"
                                      "property list uchar int vertex_indices\nend_header\n");
  EXPECT_THAT(BadInputMessage([&] { ReadPointCloud(dir / "nan.ply"); }),
              AllOf(HasSubstr("nan.ply"), HasSubstr("vertex 1 has a non-finite coordinate")));
  EXPECT_THAT(BadInputMessage([&] { ReadPointCloud(dir / "noxyz.ply"); }),
              AllOf(HasSubstr("noxyz.ply"), HasSubstr("no x, y, z")));
  EXPECT_THAT(BadInputMessage([&] { ReadPointCloud(dir / "novertex.ply"); }),
              AllOf(HasSubstr("novertex.ply"), HasSubstr("no vertex element")));
}

TEST(PointCloud, MismatchedPropertiesAreABug) {
  ScratchDir dir;
  PointCloud c = MakeCloud(3);
  c.scales.pop_back();
  EXPECT_THROW(WritePointCloud(dir / "x.ply", c), InternalError);
}

}  // namespace
}  // namespace benthic
