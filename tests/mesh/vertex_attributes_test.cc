// Normals from the faces, colours and confidence from the nearest samples, exactly.
#include "benthic/mesh/vertex_attributes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace benthic {
namespace {

TEST(VertexAttributes, NormalsAreTheAreaWeightedFaceNormals) {
  TriangleMesh mesh;
  // Two faces on a hinge along x: one in the plane z = 0 (area 2), one in y = 0 (area 1).
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}};
  mesh.faces = {{0, 1, 2}, {0, 3, 1}};
  SetVertexNormals(mesh);
  ASSERT_EQ(mesh.normals.size(), 4u);
  EXPECT_NEAR((mesh.normals[2] - Eigen::Vector3f(0, 0, 1)).norm(), 0, 1e-6);
  EXPECT_NEAR((mesh.normals[3] - Eigen::Vector3f(0, 1, 0)).norm(), 0, 1e-6);
  // Shared: (0, 0, 2) + (0, 1, 0) areas, normalised.
  EXPECT_NEAR((mesh.normals[0] - Eigen::Vector3f(0, 1, 2).normalized()).norm(), 0, 1e-6);
}

TEST(VertexAttributes, ColoursAndConfidenceComeFromTheNearestSamples) {
  PointCloud cloud;
  cloud.positions = {{0, 0, 0}, {1, 0, 0}};
  cloud.colours = {{1, 0, 0}, {0, 0, 1}};
  cloud.scales = {0.1f, 0.1f};
  cloud.confidences = {0.8f, 0.5f};
  const SampleIndex index(cloud.positions);
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0.1}, {0.45, 0, 0}, {1, 0, 0}};
  SetAttributesFromSamples(mesh, cloud, index);
  // On a sample: its colour (the other's weight is exp(-50) ~ 0) and confidence.
  EXPECT_NEAR((mesh.colours[2] - Eigen::Vector3f(0, 0, 1)).norm(), 0, 1e-6);
  EXPECT_NEAR(mesh.confidences[2], 0.5, 1e-6);
  // One scale away: the sample's confidence times exp(-1/2).
  EXPECT_NEAR(mesh.confidences[0], 0.8 * std::exp(-0.5), 1e-6);
  // Between them, 4.5 and 5.5 scales away: the colours by their weights.
  const double w0 = std::exp(-0.5 * 4.5 * 4.5), w1 = std::exp(-0.5 * 5.5 * 5.5);
  EXPECT_NEAR(mesh.colours[1].x(), w0 / (w0 + w1), 1e-5);
  EXPECT_NEAR(mesh.colours[1].z(), w1 / (w0 + w1), 1e-5);
  EXPECT_NEAR(mesh.confidences[1], 0.8 * w0, 1e-9);
  // A mesher's own confidence (FSSR's) is kept.
  TriangleMesh fssr = mesh;
  fssr.confidences = {3, 4, 5};
  SetAttributesFromSamples(fssr, cloud, index);
  EXPECT_EQ(fssr.confidences, (std::vector<float>{3, 4, 5}));
}

}  // namespace
}  // namespace benthic
