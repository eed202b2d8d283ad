// benthic-texture's output as another program reads it: Open3D 0.16's mesh reader
// (open3d::io::ReadTriangleMesh, tinyobjloader inside) loads texture/mesh.obj with its texture,
// and the colour its texture holds at each face's texture coordinates is the board's.
#include <gtest/gtest.h>

#include <open3d/Open3D.h>

#include <cmath>

#include "benthic/texture/texture.h"
#include "benthic/texture/texture_output.h"
#include "plane_views.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

TEST(Open3dReader, LoadsTheTexturedMeshAndUsesItsTextureCoordinates) {
  BoardScene scene;
  for (int i = 0; i < 3; ++i) scene.Add(DownView(i, {0.3 + 0.2 * i, 0.5, 1.0}, 120, 100, 100));
  const TriangleMesh& mesh = scene.mesh;
  const TextureResult r =
      TextureMesh(mesh, "board", scene.views, scene.Loader(), TextureOptions(), NoProgress());
  const ScratchDir dir;
  const std::string out = dir / "texture";
  WriteTextureOutput(out, mesh, r.atlas, "{}\n");

  open3d::geometry::TriangleMesh read;
  ASSERT_TRUE(open3d::io::ReadTriangleMesh(out + "/mesh.obj", read));
  ASSERT_EQ(read.triangles_.size(), mesh.faces.size());
  ASSERT_EQ(read.triangle_uvs_.size(), 3 * mesh.faces.size());
  ASSERT_EQ(read.triangle_material_ids_.size(), mesh.faces.size());
  double worst = 0;
  for (std::size_t f = 0; f < read.triangles_.size(); ++f) {
    // Open3D keeps one texture per material (after an empty one) and flips each on loading, so
    // that row v * height holds texture coordinate v.
    const open3d::geometry::Image& texture = read.textures_.at(read.triangle_material_ids_[f]);
    ASSERT_FALSE(texture.IsEmpty());
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      uv += read.triangle_uvs_[3 * f + k] / 3;
      p += read.vertices_[read.triangles_[f][k]] / 3;
    }
    const int x = static_cast<int>(uv.x() * texture.width_);
    const int y = static_cast<int>(uv.y() * texture.height_);
    const Eigen::Vector3d expected = BoardAlbedo(p.x(), p.y()).array().pow(1 / kGamma);
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(*texture.PointerAt<std::uint8_t>(x, y, c) / 255.0 - expected[c]));
    }
  }
  EXPECT_LT(worst, 0.025);  // as in texture_mesh_test: half a pixel on a smooth colour, 8 bits
}

}  // namespace
}  // namespace benthic
