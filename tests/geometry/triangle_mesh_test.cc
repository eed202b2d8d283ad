// Triangle meshes in PLY and OBJ/MTL: round trips with normals, colours, confidences, texture
// coordinates and materials; polygons as fans; bad files refused naming the file and line.
#include "benthic/geometry/triangle_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "benthic/geometry/obj.h"
#include "benthic/geometry/ply.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::BadInputMessage;
using testing::ScratchDir;
using testing::WriteTextFile;

// Two triangles of a unit square, textured with two materials.
TriangleMesh Square() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}};
  m.normals.assign(4, Eigen::Vector3f(0, 0, 1));
  m.colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.confidences = {0.25f, 1.5f, 0, 7};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  m.face_materials = {0, 1};
  m.materials = {{"atlas0", "texture_0.png"}, {"atlas1", "texture_1.png"}};
  return m;
}

TEST(TriangleMesh, PlyRoundTripKeepsEveryPerVertexAndPerCornerProperty) {
  ScratchDir dir;
  const TriangleMesh m = Square();
  WriteMeshPly(dir / "m.ply", m, {"a comment"});
  const TriangleMesh r = ReadMeshPly(dir / "m.ply");
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.normals, m.normals);
  EXPECT_EQ(r.colours, m.colours);
  EXPECT_EQ(r.confidences, m.confidences);
  EXPECT_EQ(r.faces, m.faces);
  EXPECT_EQ(r.uvs, m.uvs);
}

TEST(TriangleMesh, PlyPolygonsAreFansAndTheirTexcoordsFollow) {
  ScratchDir dir;
  WriteTextFile(dir / "q.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0.5\n"
                "4 0 1 2 3 8 0 0 1 0 1 1 0 1\n");
  const TriangleMesh m = ReadMeshPly(dir / "q.ply");
  EXPECT_THAT(m.faces, ElementsAre(Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)));
  ASSERT_TRUE(m.HasUvs());
  EXPECT_EQ(m.uvs[4], Eigen::Vector2f(1, 1));
  EXPECT_EQ(m.uvs[5], Eigen::Vector2f(0, 1));
  EXPECT_FALSE(m.HasColour());
}

TEST(TriangleMesh, ObjRoundTripWithMaterials) {
  ScratchDir dir;
  const TriangleMesh m = Square();
  WriteObj(dir / "mesh.obj", m);
  const std::string mtl = testing::ReadTextFile(dir / "mesh.mtl");
  EXPECT_THAT(mtl, AllOf(HasSubstr("newmtl atlas0"), HasSubstr("map_Kd texture_1.png")));
  const TriangleMesh r = ReadObj(dir / "mesh.obj");
  EXPECT_EQ(r.vertices, m.vertices);  // 17 digits
  EXPECT_EQ(r.faces, m.faces);
  EXPECT_EQ(r.uvs, m.uvs);
  EXPECT_EQ(r.face_materials, m.face_materials);
  ASSERT_EQ(r.materials.size(), 2u);
  EXPECT_EQ(r.materials[1].name, "atlas1");
  EXPECT_EQ(r.materials[1].diffuse_map, "texture_1.png");
}

TEST(TriangleMesh, ObjCornersNegativeIndicesAndMissingMaterialFile) {
  ScratchDir dir;
  WriteTextFile(dir / "m.obj", "# obj\nmtllib lost.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                               "vn 0 0 1\nvt 0 0\nusemtl a\nf 1/1/1 2/1/1 3/1/1 4/1/1\n"
                               "f -4//1 -2//1 -1//1\n");
  const TriangleMesh m = ReadObj(dir / "m.obj");  // the lost MTL is a warning only
  EXPECT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.faces[2], Eigen::Vector3i(0, 2, 3));
  EXPECT_FALSE(m.HasUvs());  // the last face has none
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].name, "a");
  EXPECT_TRUE(m.materials[0].diffuse_map.empty());
}

TEST(TriangleMesh, ObjCommentsWindowsLineEndsAndShortTextureCoordinates) {
  ScratchDir dir;
  WriteTextFile(dir / "w.mtl", "newmtl skin\r\nmap_Kd skin.png\r\n");
  WriteTextFile(dir / "w.obj", "mtllib w.mtl\r\nv 0 0 0 # the origin\r\nv 1 0 0\r\nv 0 1 0\r\n"
                               "vt 0.5\r\nvt 1 1\r\nvt 0 1 0\r\nusemtl skin\r\nf 1/1 2/2 3/3\r\n");
  const TriangleMesh m = ReadObj(dir / "w.obj");
  ASSERT_EQ(m.vertices.size(), 3u);
  ASSERT_TRUE(m.HasUvs());
  EXPECT_EQ(m.uvs[0], Eigen::Vector2f(0.5f, 0));
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].name, "skin");
  EXPECT_EQ(m.materials[0].diffuse_map, "skin.png");
}

TEST(TriangleMesh, ObjTextureCoordinatesThatAreNotThereLeaveTheMeshUntextured) {
  ScratchDir dir;
  WriteTextFile(dir / "t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/4 3/1\n");
  const TriangleMesh m = ReadObj(dir / "t.obj");
  EXPECT_EQ(m.faces.size(), 1u);
  EXPECT_FALSE(m.HasUvs());
}

TEST(TriangleMesh, BadFilesAreRefusedNamingTheFileAndLine) {
  ScratchDir dir;
  const std::pair<std::string, std::string> obj_cases[] = {
      {"v 0 0\n", "line 1: a vertex needs 3 coordinates"},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face needs at least 3 vertices"},
      {"v 0 0 0\nf 1 2 3\n", "line 2: face index 2 refers to no vertex"},
      {"v 0 0 0\nf 1 x 1\n", "bad face corner index 'x'"},
      {"v 0 0 nan\n", "vertex 0 has a non-finite coordinate"},
  };
  int n = 0;
  for (const auto& [text, message] : obj_cases) {
    const std::string path = dir / ("bad" + std::to_string(n++) + ".obj");
    WriteTextFile(path, text);
    EXPECT_THAT(BadInputMessage([&] { ReadObj(path); }), AllOf(HasSubstr(path), HasSubstr(message)));
  }
  WriteTextFile(dir / "f.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 1\n"
                               "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n"
                               "0 1 0\n3 0 1 5\n");
  WriteTextFile(dir / "huge.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                  "property float y\nproperty float z\nelement face 1\n"
                                  "property list uchar uint vertex_indices\nend_header\n0 0 0\n"
                                  "1 0 0\n0 1 0\n3 0 1 4000000000\n");
  EXPECT_THAT(BadInputMessage([&] { ReadMeshPly(dir / "huge.ply"); }),
              AllOf(HasSubstr("huge.ply"), HasSubstr("triangle 0 refers to a vertex that does not exist")));
  WriteTextFile(dir / "two.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n0 0 0\n"
                                 "1 0 0\n0 1 0\n2 0 1\n");
  WriteTextFile(dir / "nolist.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 0\n"
                                    "property int a\nend_header\n");
  EXPECT_THAT(BadInputMessage([&] { ReadMeshPly(dir / "f.ply"); }),
              AllOf(HasSubstr("f.ply"), HasSubstr("triangle 0 refers to a vertex that does not exist")));
  EXPECT_THAT(BadInputMessage([&] { ReadMeshPly(dir / "two.ply"); }),
              AllOf(HasSubstr("two.ply"), HasSubstr("face 0 has fewer than 3 vertices")));
  EXPECT_THAT(BadInputMessage([&] { ReadMeshPly(dir / "nolist.ply"); }),
              AllOf(HasSubstr("nolist.ply"), HasSubstr("no vertex_indices list")));
}

}  // namespace
}  // namespace benthic
