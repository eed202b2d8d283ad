// Cleaning on hand-made meshes: small components, repeated-vertex, degenerate, needle and cap
// faces, non-manifold edges and vertices, decimation to a budget; attributes follow the vertices.
#include "benthic/mesh/clean.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace benthic {
namespace {

// An n x n grid of unit cells from `origin` in the plane z = 0, each cell split along its
// diagonal from (i, j) to (i + 1, j + 1), counter-clockwise seen from +z.
void AddGrid(TriangleMesh& mesh, int n, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) mesh.vertices.push_back(origin + Eigen::Vector3d(i, j, 0));
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = base + j * (n + 1) + i;
      mesh.faces.emplace_back(a, a + 1, a + n + 2);
      mesh.faces.emplace_back(a, a + n + 2, a + n + 1);
    }
  }
}

double Area(const TriangleMesh& mesh) {
  double area = 0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    area += 0.5 * (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                      .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]])
                      .norm();
  }
  return area;
}

// The thinnest face: min over faces of min(shortest edge, height) / longest edge.
double Thinnest(const TriangleMesh& mesh) {
  double thinnest = 1;
  for (const Eigen::Vector3i& f : mesh.faces) {
    double l[3];
    for (int k = 0; k < 3; ++k) l[k] = (mesh.vertices[f[(k + 1) % 3]] - mesh.vertices[f[k]]).norm();
    const double longest = std::max({l[0], l[1], l[2]});
    const double area2 = (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                             .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]])
                             .norm();
    thinnest = std::min({thinnest, std::min({l[0], l[1], l[2]}) / longest, area2 / longest / longest});
  }
  return thinnest;
}

TEST(Clean, SmallComponentsAreRemoved) {
  TriangleMesh mesh;
  AddGrid(mesh, 10);                                  // 200 faces
  AddGrid(mesh, 2, Eigen::Vector3d(20, 0, 0));        // 8 faces
  mesh.vertices.insert(mesh.vertices.end(), {{30, 0, 0}, {31, 0, 0}, {30, 1, 0}});
  mesh.faces.emplace_back(mesh.vertices.size() - 3, mesh.vertices.size() - 2, mesh.vertices.size() - 1);
  mesh.vertices.emplace_back(50, 50, 50);              // used by no face
  const auto [components, faces] = RemoveSmallComponents(mesh, 10);
  EXPECT_EQ(components, 2u);
  EXPECT_EQ(faces, 9u);
  EXPECT_EQ(mesh.faces.size(), 200u);
  EXPECT_EQ(mesh.vertices.size(), 121u);
  for (const Eigen::Vector3d& v : mesh.vertices) EXPECT_LE(v.x(), 10);
}

TEST(Clean, NeedlesAreCollapsedCapsFlippedAndDegenerateFacesRemoved) {
  TriangleMesh mesh;
  AddGrid(mesh, 4);
  mesh.vertices[2 * 5 + 2] = {2.99, 2, 0};  // (2, 2) next to (3, 2): two needles on that edge
  // A cap (its apex 0.01 from its longest edge) beside a face across that edge.
  const int c = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), {{10, 0, 0}, {12, 0, 0}, {11, 0.01, 0}, {11, -1, 0}});
  mesh.faces.emplace_back(c, c + 1, c + 2);
  mesh.faces.emplace_back(c + 1, c, c + 3);
  // A lone face with no area (collinear corners): it can be neither collapsed nor flipped.
  const int d = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), {{20, 0, 0}, {21, 0, 0}, {22, 0, 0}});
  mesh.faces.emplace_back(d, d + 1, d + 2);
  mesh.faces.emplace_back(0, 0, 1);  // a repeated vertex
  EXPECT_EQ(DropRepeatedVertexFaces(mesh), 1u);
  const double area = Area(mesh);
  const ThinFaceStats stats = RepairThinFaces(mesh, 0.05);
  EXPECT_EQ(stats.refused, 0u);
  EXPECT_EQ(stats.collapsed, 1u);  // one collapse removes both needles
  EXPECT_EQ(stats.flipped, 1u);
  EXPECT_EQ(stats.removed, 1u);
  EXPECT_EQ(mesh.faces.size(), 32u - 2 + 2);
  EXPECT_GE(Thinnest(mesh), 0.05);
  EXPECT_NEAR(Area(mesh), area, 0.02);  // the plane is still covered (the needles had no area)
}

TEST(Clean, AThirdFaceOnAnEdgeIsRefused) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  mesh.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const ThinFaceStats stats = RepairThinFaces(mesh, 0.05);
  EXPECT_EQ(stats.refused, 1u);
  EXPECT_EQ(mesh.faces.size(), 2u);
  EXPECT_EQ(mesh.vertices.size(), 4u);  // the third face's own corner went with it
}

TEST(Clean, ANonManifoldVertexIsSplitWithItsAttributes) {
  TriangleMesh mesh;
  // Two fans meeting at vertex 0 only (a bow tie), and a third face joined to the first by an edge.
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 1, 0}};
  mesh.faces = {{0, 1, 2}, {0, 3, 4}, {1, 5, 2}};
  mesh.colours.assign(6, Eigen::Vector3f(0.1f, 0.2f, 0.3f));
  mesh.colours[0] = {1, 0, 0};
  mesh.confidences = {7, 1, 1, 1, 1, 1};
  EXPECT_EQ(SplitNonManifoldVertices(mesh), 1u);
  ASSERT_EQ(mesh.vertices.size(), 7u);
  EXPECT_EQ(mesh.faces[0][0], 0);
  EXPECT_EQ(mesh.faces[1][0], 6);  // the second fan has its own copy
  EXPECT_EQ(mesh.vertices[6], mesh.vertices[0]);
  EXPECT_EQ(mesh.colours[6], Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(mesh.confidences[6], 7);
  EXPECT_EQ(SplitNonManifoldVertices(mesh), 0u);  // manifold now
  // Split, the second fan is a component of its own.
  EXPECT_EQ(RemoveSmallComponents(mesh, 2).second, 1u);
}

TEST(Clean, DecimationMeetsTheBudgetAndKeepsTheVerticesWhereTheyWere) {
  TriangleMesh mesh;
  AddGrid(mesh, 40);  // 3200 faces
  // A gentle bump, so that the quadrics have something to keep.
  for (Eigen::Vector3d& v : mesh.vertices) v.z() = 2 * std::exp(-((v.x() - 20) * (v.x() - 20) + (v.y() - 20) * (v.y() - 20)) / 50);
  for (const Eigen::Vector3d& v : mesh.vertices) mesh.confidences.push_back(static_cast<float>(v.x() + 100 * v.y()));
  CleanOptions options;
  options.faces = 500;
  const CleanStats stats = CleanMesh(mesh, options);
  EXPECT_EQ(stats.faces_before_decimation, 3200u);
  EXPECT_LE(mesh.faces.size(), 500u);
  EXPECT_GE(mesh.faces.size(), 450u);
  // Half-edge collapses leave the surviving vertices in place, with their own attributes.
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    EXPECT_FLOAT_EQ(mesh.confidences[v], static_cast<float>(mesh.vertices[v].x() + 100 * mesh.vertices[v].y()));
  }
  EXPECT_NEAR(Area(mesh), 1600, 80);
}

TEST(Clean, ACleanMeshIsLeftAsItWas) {
  TriangleMesh mesh;
  AddGrid(mesh, 12);
  const TriangleMesh before = mesh;
  const CleanStats stats = CleanMesh(mesh, CleanOptions{});
  EXPECT_EQ(stats.non_manifold_faces + stats.needles_collapsed + stats.caps_flipped +
                stats.thin_faces_removed + stats.vertices_split + stats.components_removed,
            0u);
  EXPECT_EQ(mesh.vertices, before.vertices);
  EXPECT_EQ(mesh.faces, before.faces);
}

}  // namespace
}  // namespace benthic
