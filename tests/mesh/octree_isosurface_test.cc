// The octree isosurface on exact functions: a sphere on a uniform and on random adaptive
// octrees (closed, every edge shared by exactly two faces, outward, genus 0), a plane (every
// vertex exactly on it, normals towards positive values), random signs (no crack whatever the
// values: every edge shared by exactly two faces), the same output for any thread count.
#include "benthic/mesh/octree_isosurface.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <functional>
#include <random>

#include "mesh/mesh_checks.h"

namespace benthic {
namespace {

using testing::CountEdges;
using testing::EulerCharacteristic;
using testing::SignedVolume6;

// The leaves of a random octree on the unit cube: every node above `min_level` is split, and
// below it with probability `p` while `refine` holds for the node (its lowest corner and side).
std::vector<NodeKey> RandomLeaves(unsigned seed, int min_level, int max_level, double p,
                                  const std::function<bool(const Eigen::Vector3d&, double)>& refine) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<NodeKey> leaves, todo{1};
  while (!todo.empty()) {
    const NodeKey node = todo.back();
    todo.pop_back();
    const int level = NodeLevel(node);
    const double side = 1.0 / (1 << level);
    const Eigen::Vector3d lo = NodeCell(node).cast<double>() * side;
    const bool split = level < min_level || (level < max_level && refine(lo, side) && u(rng) < p);
    if (!split) {
      leaves.push_back(node);
      continue;
    }
    for (NodeKey c = node << 3; c < (node << 3) + 8; ++c) todo.push_back(c);
  }
  return leaves;
}

std::vector<float> Sample(const LinearOctree& octree, const std::function<double(const Eigen::Vector3d&)>& f) {
  std::vector<float> values;
  for (CornerKey k : octree.corners) values.push_back(static_cast<float>(f(octree.Position(UnMorton3(k)))));
  return values;
}

const Eigen::Vector3d kCentre(0.52, 0.47, 0.5);
constexpr double kRadius = 0.31;
double Sphere(const Eigen::Vector3d& p) { return (p - kCentre).norm() - kRadius; }

// Near the sphere (the node's box within a node's diagonal of its surface).
bool NearSphere(const Eigen::Vector3d& lo, double side) {
  return std::abs(Sphere(lo + Eigen::Vector3d::Constant(side / 2))) < side;
}

void ExpectClosedSphere(const LinearOctree& octree, double tolerance) {
  const IsoSurface s = ExtractIsoSurface(octree, Sample(octree, Sphere));
  ASSERT_GT(s.faces.size(), 100u);
  const auto c = CountEdges(s.faces);
  EXPECT_EQ(c.boundary, 0u);
  EXPECT_EQ(c.more, 0u);
  EXPECT_EQ(c.unmatched, 0u);
  EXPECT_EQ(c.degenerate, 0u);
  EXPECT_EQ(c.shared_by_two, c.edges);
  EXPECT_EQ(EulerCharacteristic(s.faces), 2);
  const double volume = SignedVolume6(s.positions, s.faces) / 6;
  EXPECT_NEAR(volume, 4.0 / 3 * M_PI * std::pow(kRadius, 3), 0.04 * 4.0 / 3 * M_PI * std::pow(kRadius, 3));
  double worst = 0;
  for (std::size_t i = 0; i < s.edge_vertices.size(); ++i) worst = std::max(worst, std::abs(Sphere(s.positions[i])));
  EXPECT_LT(worst, tolerance);
}

TEST(OctreeIsoSurface, SphereOnAUniformOctreeIsClosedAndOutward) {
  std::vector<NodeKey> nodes;
  for (int x = 0; x < 32; ++x)
    for (int y = 0; y < 32; ++y)
      for (int z = 0; z < 32; ++z) nodes.push_back(MakeNodeKey(5, {x, y, z}));
  const LinearOctree octree = BuildLinearOctree(Eigen::Vector3d::Zero(), 1, nodes);
  EXPECT_EQ(octree.leaves.size(), 32768u);
  EXPECT_EQ(octree.corners.size(), 33u * 33 * 33);
  // The distance function's linear interpolation on edges of 1/32: within h^2 / (2 R).
  ExpectClosedSphere(octree, 0.002);
}

TEST(OctreeIsoSurface, SphereOnRandomAdaptiveOctreesIsClosedWithoutCracks) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const LinearOctree octree =
        BuildLinearOctree(Eigen::Vector3d::Zero(), 1, RandomLeaves(seed, 3, 6 + seed % 2, 0.6, NearSphere));
    ASSERT_GT(octree.depth, 5);
    ExpectClosedSphere(octree, 0.01);
  }
}

TEST(OctreeIsoSurface, RandomSignsNeverLeaveACrack) {
  for (unsigned seed = 1; seed <= 16; ++seed) {
    SCOPED_TRACE(seed);
    const auto everywhere = [](const Eigen::Vector3d&, double) { return true; };
    const LinearOctree octree = BuildLinearOctree(Eigen::Vector3d::Zero(), 1, RandomLeaves(seed, 1, 5, 0.45, everywhere));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1);
    std::vector<float> values(octree.corners.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Eigen::Vector3i g = UnMorton3(octree.corners[i]);
      const bool on_cube = g.minCoeff() == 0 || g.maxCoeff() == (1 << octree.depth);
      values[i] = on_cube ? 1.0f : u(rng);  // outside on the cube's faces: a closed surface
    }
    const IsoSurface s = ExtractIsoSurface(octree, values);
    ASSERT_GT(s.faces.size(), 0u);
    const auto c = CountEdges(s.faces);
    EXPECT_EQ(c.boundary, 0u);
    EXPECT_EQ(c.more, 0u);
    EXPECT_EQ(c.unmatched, 0u);
    EXPECT_EQ(c.degenerate, 0u);
    EXPECT_GT(SignedVolume6(s.positions, s.faces), 0);
  }
}

TEST(OctreeIsoSurface, PlaneVerticesLieExactlyOnThePlaneAndFacesPointToPositiveValues) {
  const auto near = [](const Eigen::Vector3d& lo, double side) { return lo.z() < 0.3141 + side && lo.z() + side > 0.3141 - side; };
  const LinearOctree octree = BuildLinearOctree(Eigen::Vector3d::Zero(), 1, RandomLeaves(7, 2, 7, 0.7, near));
  const IsoSurface s = ExtractIsoSurface(octree, Sample(octree, [](const Eigen::Vector3d& p) { return p.z() - 0.3141; }));
  ASSERT_GT(s.faces.size(), 100u);
  for (const Eigen::Vector3d& p : s.positions) EXPECT_NEAR(p.z(), 0.3141, 1e-7);
  double area = 0;
  for (const Eigen::Vector3i& f : s.faces) {
    const Eigen::Vector3d n = (s.positions[f[1]] - s.positions[f[0]]).cross(s.positions[f[2]] - s.positions[f[0]]);
    EXPECT_GE(n.z(), 0);
    area += n.z() / 2;
  }
  EXPECT_NEAR(area, 1.0, 1e-9);  // the plane spans the cube once: nothing folds over
  const auto c = CountEdges(s.faces);
  EXPECT_EQ(c.more, 0u);
  EXPECT_EQ(c.unmatched, c.boundary);  // open only at the cube's sides
  for (const Eigen::Vector3i& f : s.faces) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = s.positions[f[k]];
      EXPECT_TRUE(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1);
    }
  }
}

TEST(OctreeIsoSurface, SameSurfaceForAnyThreadCount) {
  const LinearOctree octree = BuildLinearOctree(Eigen::Vector3d::Zero(), 1, RandomLeaves(3, 3, 7, 0.6, NearSphere));
  const std::vector<float> values = Sample(octree, Sphere);
  IsoSurface one, three;
  tbb::task_arena(1).execute([&] { one = ExtractIsoSurface(octree, values); });
  tbb::task_arena(3).execute([&] { three = ExtractIsoSurface(octree, values); });
  EXPECT_EQ(one.faces, three.faces);
  EXPECT_EQ(one.positions, three.positions);
}

}  // namespace
}  // namespace benthic
