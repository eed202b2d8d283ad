// Texturing on exact inputs: a board of known colour seen by three cameras whose images were
// rendered by hand (plane_views.h). The atlas's colour at each point's texture coordinates is
// the board's there; the vertex colours too; bad input is refused naming the option or file.
#include "benthic/texture/texture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plane_views.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

constexpr double kSize = 1.0;

// Three cameras 1 m over the board, each seeing 1.2 x 1.0 m of it.
BoardScene Scene() {
  BoardScene scene(kSize);
  for (int i = 0; i < 3; ++i) scene.Add(DownView(i, {0.3 + 0.2 * i, 0.5, 1.0}, 120, 100, 100));
  return scene;
}

Eigen::Vector3d Encoded(const Eigen::Vector3d& linear) {
  return linear.array().pow(1 / kGamma);
}

// The largest difference between the atlas and the board's colour over points spread on every
// face (barycentric (1/6, 1/6, 2/3) and its rotations, and the centroid).
double WorstTexelError(const TriangleMesh& mesh, const Atlas& atlas) {
  double worst = 0;
  const std::vector<Eigen::Vector3d> weights = {
      {1 / 3.0, 1 / 3.0, 1 / 3.0}, {1 / 6.0, 1 / 6.0, 2 / 3.0}, {1 / 6.0, 2 / 3.0, 1 / 6.0},
      {2 / 3.0, 1 / 6.0, 1 / 6.0}};
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for (const Eigen::Vector3d& w : weights) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      Eigen::Vector2f uv = Eigen::Vector2f::Zero();
      for (int k = 0; k < 3; ++k) {
        p += w[k] * mesh.vertices[mesh.faces[f][k]];
        uv += static_cast<float>(w[k]) * atlas.uvs[3 * f + k];
      }
      const Eigen::Vector3d expected = Encoded(BoardAlbedo(p.x(), p.y()));
      worst = std::max(worst, (TexelAt(atlas, atlas.face_texture[f], uv) - expected).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

TEST(TextureMesh, TheAtlasHoldsTheBoardsColourAtEveryTextureCoordinate) {
  const BoardScene scene = Scene();
  TextureOptions o;
  const TextureResult r = TextureMesh(scene.mesh, "board", scene.views, scene.Loader(), o, NoProgress());
  EXPECT_EQ(r.summary.faces, 200u);
  EXPECT_EQ(r.summary.textured_faces, 200u);
  ASSERT_EQ(r.atlas.textures.size(), 1u);
  ASSERT_EQ(r.atlas.uvs.size(), 600u);
  // A texel is the pixel whose centre is nearest: the board's colour within 0.7 pixels (7 mm,
  // where it changes by at most 0.02 encoded) plus rounding to 8 bits.
  EXPECT_LT(WorstTexelError(scene.mesh, r.atlas), 0.025);
  for (std::size_t v = 0; v < scene.mesh.vertices.size(); ++v) {
    const Eigen::Vector3d& p = scene.mesh.vertices[v];
    // A vertex on the board's edge is sampled (bilinear) half from beyond it.
    if (p.x() == 0 || p.y() == 0 || p.x() == kSize || p.y() == kSize) continue;
    const Eigen::Vector3d expected = Encoded(BoardAlbedo(p.x(), p.y()));
    EXPECT_LT((r.atlas.vertex_colours[v].cast<double>() - expected).cwiseAbs().maxCoeff(), 0.01) << v;
  }
}

TEST(TextureMesh, FacesNoViewSeesHaveNoTextureAndTheRestIsTextured) {
  BoardScene scene = Scene();
  // A second board far to the side, which no camera sees.
  const TriangleMesh far = Board(kSize, 2);
  const int base = static_cast<int>(scene.mesh.vertices.size());
  for (const Eigen::Vector3d& v : far.vertices) scene.mesh.vertices.push_back(v + Eigen::Vector3d(5, 0, 0));
  for (const Eigen::Vector3i& f : far.faces) scene.mesh.faces.push_back(f + Eigen::Vector3i::Constant(base));
  const TextureResult r =
      TextureMesh(scene.mesh, "board", scene.views, scene.Loader(), TextureOptions(), NoProgress());
  EXPECT_EQ(r.summary.textured_faces, 200u);
  for (std::size_t f = 0; f < scene.mesh.faces.size(); ++f) {
    EXPECT_EQ(r.atlas.face_texture[f], f < 200 ? 0 : -1) << f;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2f& uv = r.atlas.uvs[3 * f + k];
      if (f >= 200) {
        EXPECT_EQ(uv, Eigen::Vector2f::Zero()) << f;
      } else {
        EXPECT_TRUE(uv.minCoeff() >= 0 && uv.maxCoeff() <= 1) << f << ": " << uv.transpose();
      }
    }
  }
  for (std::size_t v = 121; v < scene.mesh.vertices.size(); ++v) {
    EXPECT_EQ(r.atlas.vertex_colours[v], Eigen::Vector3f::Constant(0.5f));
  }
}

TEST(TextureMesh, AMeshNoCameraSeesIsBadInput) {
  BoardScene scene = Scene();
  for (Eigen::Vector3d& v : scene.mesh.vertices) v.z() += 2;  // above the cameras
  EXPECT_NE(BadInputMessage([&] {
              TextureMesh(scene.mesh, "board.ply", scene.views, scene.Loader(), TextureOptions(),
                          NoProgress());
            }).find("board.ply: none of the mesh's 200 faces is seen"),
            std::string::npos);
}

TEST(TextureMesh, ATextureLimitSmallerThanAChartIsBadInput) {
  const BoardScene scene = Scene();
  TextureOptions o;
  o.max_texture_size = 16;
  EXPECT_NE(BadInputMessage([&] {
              TextureMesh(scene.mesh, "board", scene.views, scene.Loader(), o, NoProgress());
            }).find("--max-texture-size 16"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
