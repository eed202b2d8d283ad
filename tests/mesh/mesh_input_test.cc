// The input cloud of benthic-mesh: what it reads, and the bad input it refuses naming the file.
#include "benthic/mesh/mesh_input.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "benthic/geometry/triangle_mesh.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::BadInputMessage;
using testing::ScratchDir;

PointCloud Oriented(int n) {
  PointCloud cloud;
  for (int i = 0; i < n; ++i) {
    cloud.positions.emplace_back(0.01 * i, 0.02 * i, 0);
    cloud.normals.emplace_back(0, 0, 2);  // not of unit length: the reader makes it so
  }
  return cloud;
}

TEST(MeshInput, ReadsAnOrientedCloudWithUnitNormals) {
  ScratchDir dir;
  PointCloud written = Oriented(3);
  written.scales = {0.001f, 0.002f, 0.003f};
  WritePointCloud(dir / "c.ply", written);
  const PointCloud read = ReadMeshInput(dir / "c.ply");
  ASSERT_EQ(read.size(), 3u);
  EXPECT_FLOAT_EQ(read.normals[1].z(), 1.0f);
  EXPECT_FLOAT_EQ(read.scales[2], 0.003f);
}

TEST(MeshInput, BadCloudsAreRefusedNamingTheFile) {
  ScratchDir dir;
  const std::string missing = dir / "dense/fused.ply";
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(missing, "run benthic-mvs first"); }),
              HasSubstr(missing + ": no such point cloud: run benthic-mvs first"));
  testing::WriteTextFile(dir / "text.ply", "hello\n");
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "text.ply"); }),
              HasSubstr(dir / "text.ply: not a PLY file"));
  WritePointCloud(dir / "empty.ply", PointCloud{});
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "empty.ply"); }),
              HasSubstr(dir / "empty.ply: the cloud has no points"));
  PointCloud bare = Oriented(2);
  bare.normals.clear();
  WritePointCloud(dir / "bare.ply", bare);
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "bare.ply"); }),
              AllOf(HasSubstr(dir / "bare.ply: the points have no normals"),
                    HasSubstr("benthic-mvs writes them"), HasSubstr("estimate normals")));
  PointCloud zero = Oriented(2);
  zero.normals[1].setZero();
  WritePointCloud(dir / "zero.ply", zero);
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "zero.ply"); }),
              HasSubstr(dir / "zero.ply: point 1 has a zero normal"));
  PointCloud scale = Oriented(2);
  scale.scales = {0.001f, 0.0f};
  WritePointCloud(dir / "scale.ply", scale);
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "scale.ply"); }),
              HasSubstr(dir / "scale.ply: point 1 has the scale 0"));
  testing::WriteTextFile(dir / "nan.ply",
                         "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float "
                         "y\nproperty float z\nproperty float nx\nproperty float ny\nproperty "
                         "float nz\nend_header\n0 0 0 0 0 1\n0 nan 0 0 0 1\n");
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "nan.ply"); }),
              HasSubstr(dir / "nan.ply: vertex 1 has a non-finite coordinate"));
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}};
  WriteMeshPly(dir / "mesh.ply", mesh);
  EXPECT_THAT(BadInputMessage([&] { ReadMeshInput(dir / "mesh.ply"); }),
              AllOf(HasSubstr(dir / "mesh.ply: a mesh (1 faces), not a point cloud"),
                    HasSubstr("--points")));
}

}  // namespace
}  // namespace benthic
