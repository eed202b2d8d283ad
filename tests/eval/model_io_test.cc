// Reading models: PLY (ascii, both binary byte orders, clouds and meshes), OBJ, points3D.txt;
// and every kind of bad file.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "benthic/eval/model.h"
#include "benthic/eval/sampling.h"
#include "benthic/image/image_io.h"
#include "eval/shapes.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

std::string BigEndianFloat(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  if (std::endian::native == std::endian::little) bits = __builtin_bswap32(bits);
  return std::string(reinterpret_cast<const char*>(&bits), 4);
}

TEST(ModelIo, BinaryPlyRoundTrip) {
  ScratchDir dir;
  Model m = MakeTerrain(6);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) m.colours.emplace_back(i % 256 / 255.f, 0.5f, 1.f);
  WriteMeshPly(dir / "m.ply", m, {"a comment"});
  const Model r = ReadModel(dir / "m.ply");
  ASSERT_EQ(r.vertices.size(), m.vertices.size());
  ASSERT_EQ(r.faces, m.faces);
  ASSERT_TRUE(r.HasColour());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    EXPECT_LT((r.vertices[i] - m.vertices[i]).norm(), 1e-7);
    EXPECT_NEAR(r.colours[i].x(), m.colours[i].x(), 0.5 / 255);
  }
}

TEST(ModelIo, AsciiPlyWithQuadsAndExtraElements) {
  ScratchDir dir;
  WriteTextFile(dir / "q.ply",
                "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty double x\n"
                "property double y\nproperty double z\nproperty float nx\nelement face 1\n"
                "property list uchar int vertex_indices\nelement edge 1\nproperty int a\n"
                "property int b\nend_header\n0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0.5 1\n4 0 1 2 3\n"
                "0 1\n");
  const Model m = ReadModel(dir / "q.ply");
  ASSERT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.faces[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_DOUBLE_EQ(m.vertices[3].z(), 0.5);
  EXPECT_FALSE(m.HasColour());
}

TEST(ModelIo, BigEndianPointCloud) {
  ScratchDir dir;
  std::string body;
  for (float v : {1.f, 2.f, 3.f, -4.f, 5.5f, 6.f}) body += BigEndianFloat(v);
  WriteTextFile(dir / "c.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 2\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "end_header\n" + body);
  const Model m = ReadModel(dir / "c.ply");
  EXPECT_FALSE(m.IsMesh());
  ASSERT_EQ(m.vertices.size(), 2u);
  EXPECT_EQ(m.vertices[1], Eigen::Vector3d(-4, 5.5, 6));
}

TEST(ModelIo, ObjAndColmapPoints) {
  ScratchDir dir;
  WriteTextFile(dir / "m.obj", "# obj\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                               "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -4 -2 -1\n");
  const Model obj = ReadModel(dir / "m.obj");
  EXPECT_EQ(obj.faces.size(), 3u);
  EXPECT_EQ(obj.faces[2], Eigen::Vector3i(0, 2, 3));
  WriteTextFile(dir / "points3D.txt", "# 3D point list\n1 0.5 1.5 2.5 255 0 0 0.3 1 2 3 4\n"
                                      "7 1 2 3 0 255 0 0.1 2 2\n");
  const Model points = ReadModel(dir / "points3D.txt");
  ASSERT_EQ(points.vertices.size(), 2u);
  EXPECT_EQ(points.vertices[0], Eigen::Vector3d(0.5, 1.5, 2.5));
  EXPECT_FLOAT_EQ(points.colours[1].y(), 1.f);
}

TEST(ModelIo, TexturedObjColoursItsSamplesFromItsTexture) {
  // A unit square textured by a 2 x 2 image (red, green / blue, white, rows top to bottom) and a
  // triangle beside it whose material has no texture.
  ScratchDir dir;
  const std::uint8_t rgb[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  WriteImage8(dir / "t.png", rgb, 2, 2, 3);
  WriteTextFile(dir / "m.mtl", "newmtl tex\nKd 1 1 1\nmap_Kd t.png\nnewmtl plain\nKd 0.5 0.5 0.5\n");
  WriteTextFile(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                               "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                               "usemtl tex\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\nusemtl plain\nf 2/1 5/2 3/3\n");
  const Model m = ReadModel(dir / "m.obj");
  ASSERT_TRUE(m.HasTexture());
  ASSERT_EQ(m.textures.size(), 2u);
  EXPECT_EQ(m.textures[1].width, 0);  // "plain" has none
  // Texel centres: (0.25, 0.75) is the top-left texel (red), (0.75, 0.25) the bottom-right.
  EXPECT_TRUE(TextureColour(m.textures[0], {0.25f, 0.75f}).isApprox(Eigen::Vector3f(1, 0, 0)));
  EXPECT_TRUE(TextureColour(m.textures[0], {0.75f, 0.25f}).isApprox(Eigen::Vector3f(1, 1, 1)));
  EXPECT_TRUE(TextureColour(m.textures[0], {0.5f, 0.75f}).isApprox(Eigen::Vector3f(0.5, 0.5, 0)));
  EXPECT_FALSE(TextureColour(m.textures[1], {0.5f, 0.5f}).allFinite());
  const SurfaceSamples s = SampleSurface(m, 2000, 3);
  ASSERT_EQ(s.colours.size(), s.points.size());
  // Vertex 4 (x = 2) lies on the untextured triangle only; vertex 0 takes the texture at (0, 0).
  EXPECT_FALSE(s.colours[4].allFinite());
  EXPECT_TRUE(s.colours[0].isApprox(Eigen::Vector3f(0, 0, 1)));
  for (std::size_t i = s.vertex_count; i < s.points.size(); ++i) {
    const Eigen::Vector3d& p = s.points[i];
    if (p.x() > 1 + 1e-9 || (p.x() > p.y() + 1 && p.x() > 1)) {
      EXPECT_FALSE(s.colours[i].allFinite()) << i;  // on the untextured triangle
    } else if (p.x() < 1 - 1e-9) {
      // Bilinear between the four texel colours, clamped: u = x, v = y on the square.
      const double u = std::clamp(2 * p.x() - 0.5, 0.0, 1.0), w = std::clamp(1.5 - 2 * p.y(), 0.0, 1.0);
      const Eigen::Vector3f top = static_cast<float>(1 - u) * Eigen::Vector3f(1, 0, 0) + static_cast<float>(u) * Eigen::Vector3f(0, 1, 0);
      const Eigen::Vector3f bottom = static_cast<float>(1 - u) * Eigen::Vector3f(0, 0, 1) + static_cast<float>(u) * Eigen::Vector3f(1, 1, 1);
      const Eigen::Vector3f expected = static_cast<float>(1 - w) * top + static_cast<float>(w) * bottom;
      EXPECT_LT((s.colours[i] - expected).norm(), 1e-4) << p.transpose();
    }
  }
}

TEST(ModelIo, AnObjWhoseTextureIsMissingIsMeasuredWithoutColour) {
  ScratchDir dir;
  WriteTextFile(dir / "m.mtl", "newmtl tex\nmap_Kd gone.png\n");
  WriteTextFile(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
                               "usemtl tex\nf 1/1 2/2 3/3\n");
  const Model m = ReadModel(dir / "m.obj");
  EXPECT_EQ(m.faces.size(), 1u);
  EXPECT_FALSE(m.HasTexture());
  EXPECT_TRUE(SampleSurface(m, 10, 1).colours.empty());
}

TEST(ModelIo, BadFilesNameTheFileAndTheProblem) {
  ScratchDir dir;
  const std::string ply_header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  WriteTextFile(dir / "empty.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                   "property float y\nproperty float z\nend_header\n");
  WriteTextFile(dir / "nan.ply", ply_header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  WriteTextFile(dir / "short.ply", ply_header + "0 0 0\n1 0 0\n");
  WriteTextFile(dir / "index.ply", ply_header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  WriteTextFile(dir / "fake.ply", "solid cube\nfacet normal 0 0 1\n");
  WriteTextFile(dir / "notes.txt", "hello");
  WriteTextFile(dir / "bad.obj", "v 0 0\n");
  WriteTextFile(dir / "empty.obj", "# nothing\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty.ply", "empty"},         {"nan.ply", "non-finite"},
      {"short.ply", "truncated"},    {"index.ply", "does not exist"},
      {"fake.ply", "not a PLY file"}, {"notes.txt", "not a PLY or OBJ file"},
      {"bad.obj", "3 coordinates"},   {"empty.obj", "empty"},
      {"missing.ply", "no such file"}};
  for (const auto& [name, needle] : cases) {
    const std::string message = BadInputMessage([&] { ReadModel(dir / name); });
    EXPECT_NE(message.find(dir / name), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << name << ": " << message;
  }
}

TEST(ModelIo, GroundTruthMustBeAManifoldMesh) {
  Model m = MakeTerrain(4);
  m.path = "gt.ply";
  EXPECT_NO_THROW(CheckManifoldMesh(m));
  Model fin = m;  // a third triangle on the edge of the first two
  fin.vertices.emplace_back(0.1, 0.1, 1);
  fin.faces.emplace_back(fin.faces[0][0], fin.faces[0][2], static_cast<int>(fin.vertices.size()) - 1);
  Model flipped = m;
  std::swap(flipped.faces[3][0], flipped.faces[3][1]);
  Model cloud = m;
  cloud.faces.clear();
  for (const Model* bad : {&fin, &flipped, &cloud}) {
    const std::string message = BadInputMessage([&] { CheckManifoldMesh(*bad); });
    EXPECT_EQ(message.rfind("gt.ply: ", 0), 0u) << message;
  }
  EXPECT_NE(BadInputMessage([&] { CheckManifoldMesh(fin); }).find("not a manifold"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
