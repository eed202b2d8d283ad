// Seam levelling on exact inputs: the board of plane_views.h seen by three cameras, one of which
// recorded everything 0.1 brighter (an exposure step): without levelling the texture steps by
// that much where its patch meets the others', with it the step is gone.
#include "benthic/texture/levelling.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "benthic/texture/texture.h"
#include "plane_views.h"

namespace benthic {
namespace {

using namespace benthic::testing;

// Three cameras over the board, the middle one recording everything 0.1 brighter: 0.6 x 0.9 m
// footprints over x in [0.05, 0.95], y in [0.05, 0.95], so the board's edge is out of view (its
// outer faces untextured) and every seam lies on the board. The middle camera is lower (0.48 x
// 0.72 m): the best view of the board's middle.
BoardScene Scene(double step = 0.1) {
  BoardScene scene;
  for (int i = 0; i < 3; ++i) {
    Shot shot;
    if (i == 1) shot.offset = step;
    scene.Add(DownView(i, {0.35 + 0.15 * i, 0.5, i == 1 ? 0.8 : 1.0}, 60, 90, 100), shot);
  }
  return scene;
}

// The largest difference, over the board's inner edges, between what the two faces' texture
// coordinates show at the edge's midpoint.
double WorstStepInTheAtlas(const TriangleMesh& mesh, const Atlas& atlas) {
  const FaceGraph graph = BuildFaceGraph(mesh);
  double worst = 0;
  const auto inner = [&](int f) {  // not on the untextured outer ring
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = mesh.vertices[mesh.faces[f][k]];
      if (std::min(p.x(), p.y()) < 0.1 || std::max(p.x(), p.y()) > 0.9) return false;
    }
    return true;
  };
  for (const FaceGraph::Edge& e : graph.edges) {
    if (!inner(e.a) || !inner(e.b)) continue;
    std::array<Eigen::Vector3d, 2> side;
    for (int s = 0; s < 2; ++s) {
      const int f = s == 0 ? e.a : e.b;
      Eigen::Vector2f uv = Eigen::Vector2f::Zero();
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.faces[f][k];
        if (v == e.vertices[0] || v == e.vertices[1]) uv += 0.5f * atlas.uvs[3 * f + k];
      }
      side[s] = TexelAt(atlas, atlas.face_texture[f], uv);
    }
    worst = std::max(worst, (side[0] - side[1]).norm());
  }
  return worst;
}

TextureResult Texture(const BoardScene& scene, bool levelling, double blend_width) {
  TextureOptions o;
  o.levelling = levelling;
  o.blend_width = blend_width;
  return TextureMesh(scene.mesh, "board", scene.views, scene.Loader(), o, NoProgress());
}

TEST(Levelling, RemovesAKnownExposureStep) {
  const BoardScene scene = Scene();
  const TextureResult plain = Texture(scene, false, 0);
  ASSERT_GE(plain.summary.patches, 2u);
  // A seam between the brighter view and another steps by (0.1, 0.1, 0.1), 0.173 apart; most
  // seams are such (measured: 0.156 on average, the others between the outer two views).
  EXPECT_GT(plain.summary.seam_step_before, 0.14);
  EXPECT_LT(plain.summary.seam_step_before, 0.1 * std::sqrt(3.0) + 0.005);
  EXPECT_DOUBLE_EQ(plain.summary.seam_step_after, plain.summary.seam_step_before);
  EXPECT_GT(WorstStepInTheAtlas(scene.mesh, plain.atlas), 0.15);

  const TextureResult global = Texture(scene, true, 0);
  EXPECT_LT(global.summary.seam_step_after, 0.1 * global.summary.seam_step_before);
  const TextureResult both = Texture(scene, true, 20);
  EXPECT_LT(both.summary.seam_step_after, 0.02 * both.summary.seam_step_before);
  // In the atlas: what is left is the two sides' pixels being half a pixel apart on a smooth
  // colour, and 8 bits.
  EXPECT_LT(WorstStepInTheAtlas(scene.mesh, both.atlas), 0.03);
}

TEST(Levelling, LeavesASeamlessTextureAlone) {
  const BoardScene scene = Scene(0);
  const TextureResult r = Texture(scene, true, 20);
  // The two sides of a seam see the same colours (to the interpolation of the board's colour
  // between pixels): levelling moves nothing by more than an 8-bit step (measured: 0.0017).
  EXPECT_LT(r.summary.seam_step_before, 0.001);
  EXPECT_LT(r.summary.seam_step_after, 0.5 / 255);
}

}  // namespace
}  // namespace benthic
