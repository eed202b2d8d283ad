// Screened Poisson and its trimming on exact inputs: a noisy plane patch, a sphere, a plane with
// a hole, and benthic-synth's tank surface at small scale, measured against the truth.
#include "benthic/mesh/poisson.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "benthic/eval/surface.h"
#include "benthic/mesh/clean.h"
#include "benthic/mesh/surface_samples.h"
#include "benthic/mesh/trim.h"
#include "benthic/synth/scene.h"

namespace benthic {
namespace {

// A w x w square in the plane z = 0 on a grid of `cells` cells, without the faces whose centre is
// within `hole` of its centre.
TriangleMesh Square(double w, int cells, double hole = 0) {
  TriangleMesh mesh;
  const double h = w / cells;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) mesh.vertices.emplace_back(i * h - w / 2, j * h - w / 2, 0);
  }
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      if (std::hypot((i + 0.5) * h - w / 2, (j + 0.5) * h - w / 2) < hole) continue;
      const int a = j * (cells + 1) + i;
      mesh.faces.emplace_back(a, a + 1, a + cells + 2);
      mesh.faces.emplace_back(a, a + cells + 2, a + cells + 1);
    }
  }
  return mesh;
}

// Poisson, trimmed, cleaned: what benthic-mesh does before the attributes.
TriangleMesh Mesh(const PointCloud& cloud, int depth = 0) {
  PoissonOptions options;
  options.depth = depth;
  PoissonSurface surface = ReconstructPoisson(cloud, options, 2);
  const SampleIndex index(cloud.positions);
  TrimToSamples(surface.mesh, surface.densities, cloud, index, TrimOptions{}, surface.cell);
  CleanMesh(surface.mesh, CleanOptions{});
  return std::move(surface.mesh);
}

// The automatic depth: cells of the samples' spacing, one level less at a time while the
// estimated memory is over the budget.
TEST(Poisson, TheAutomaticDepthMatchesTheSpacingWithinTheMemoryBudget) {
  PointCloud cloud;  // 1.024 m wide (1.1264 m cube at scale 1.1), spacing 1 mm: 2^10 cells
  for (int j = 0; j <= 1024; j += 8) {
    for (int i = 0; i <= 1024; i += 8) {
      cloud.positions.emplace_back(i * 1e-3, j * 1e-3, 0);
      cloud.scales.push_back(1e-3f);
    }
  }
  const double cube = 1.1 * 1.024;
  EXPECT_EQ(AutomaticPoissonDepth(cloud, 1.1, 1e12), 10);  // 1.1 mm cells
  const double at10 = PoissonBytes(cloud.size(), 1e-3, cube / 1024);
  const double at9 = PoissonBytes(cloud.size(), 1e-3, cube / 512);
  EXPECT_NEAR(at9 / at10, 0.25, 1e-12);  // a quarter of the surface cells a level up
  EXPECT_EQ(AutomaticPoissonDepth(cloud, 1.1, at10 * 1.01), 10);
  EXPECT_EQ(AutomaticPoissonDepth(cloud, 1.1, at10 * 0.99), 9);
  EXPECT_EQ(AutomaticPoissonDepth(cloud, 1.1, at9 * 0.99), 8);
  EXPECT_EQ(AutomaticPoissonDepth(cloud, 1.1, 1), 5);  // never below 5
  // The measured case (benchmarks/mesh/RESULTS.md): 3.78 M points at 2 mm with 2.9 mm cells.
  EXPECT_NEAR(PoissonBytes(3777906, 0.002, 5.94 / 2048) / 1e9, 4.5, 0.1);
}

TEST(Poisson, ANoisyPlaneComesBackFlatAndTrimmedToTheSamples) {
  SurfaceSampling sampling;
  sampling.spacing = 0.005;
  sampling.noise = 0.001;
  const PointCloud cloud = SampleOrientedPoints(Square(0.3, 6), sampling);
  const TriangleMesh mesh = Mesh(cloud);
  ASSERT_GT(mesh.faces.size(), 1000u);
  double sum = 0, worst = 0;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    sum += std::abs(v.z());
    worst = std::max(worst, std::abs(v.z()));
    // Nothing beyond the samples' edge (2 scales of trimming slack).
    EXPECT_LT(std::max(std::abs(v.x()), std::abs(v.y())), 0.15 + 2 * 0.005) << v.transpose();
  }
  std::printf("plane: %zu faces, mean |z| %.5f m, max %.5f m\n", mesh.faces.size(),
              sum / mesh.vertices.size(), worst);
  // The far side of Poisson's closed blob is trimmed away: every vertex is on the plane.
  EXPECT_LT(sum / mesh.vertices.size(), 0.0005);
  EXPECT_LT(worst, 0.003);
}

TEST(Poisson, ASphereIsReconstructedWithinTheNoise) {
  // A sphere of radius 0.1 m: sampled exactly (an icosphere would be a polyhedron), by
  // normalising uniform samples of a cube's surface.
  PointCloud cloud;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0, 1);
  for (int i = 0; i < 8000; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    cloud.positions.push_back((0.1 + 0.0005 * gauss(rng)) * u);
    cloud.normals.push_back(u.cast<float>());
  }
  cloud.scales.assign(cloud.size(), 0.004f);  // sqrt(4 pi 0.1^2 / 8000)
  const TriangleMesh mesh = Mesh(cloud);
  double sum = 0, worst = 0;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    sum += std::abs(v.norm() - 0.1);
    worst = std::max(worst, std::abs(v.norm() - 0.1));
  }
  std::printf("sphere: %zu faces, mean radial error %.5f m, max %.5f m\n", mesh.faces.size(),
              sum / mesh.vertices.size(), worst);
  EXPECT_LT(sum / mesh.vertices.size(), 0.0005);
  EXPECT_LT(worst, 0.002);
  EXPECT_GT(mesh.faces.size(), 4000u);
}

TEST(Poisson, TrimmingRemovesTheSurfaceOverAHole) {
  SurfaceSampling sampling;
  sampling.spacing = 0.005;
  const PointCloud cloud = SampleOrientedPoints(Square(0.4, 40, 0.08), sampling);
  PoissonSurface surface = ReconstructPoisson(cloud, PoissonOptions{}, 2);
  // Trimming leaves at most 2 scales (or finest cells, when larger) beyond the last samples.
  const double slack = 2 * std::max(sampling.spacing, surface.cell);
  const auto in_hole = [&](const TriangleMesh& m) {
    std::size_t n = 0;
    for (const Eigen::Vector3d& v : m.vertices) n += std::hypot(v.x(), v.y()) < 0.08 - slack && std::abs(v.z()) < 0.01;
    return n;
  };
  EXPECT_GT(in_hole(surface.mesh), 100u);  // Poisson spans the hole
  const SampleIndex index(cloud.positions);
  const TrimStats stats = TrimToSamples(surface.mesh, surface.densities, cloud, index, TrimOptions{}, surface.cell);
  EXPECT_EQ(in_hole(surface.mesh), 0u);
  EXPECT_GT(stats.far + stats.low_density, 0u);
  // And what is left lies on the plane.
  for (const Eigen::Vector3d& v : surface.mesh.vertices) EXPECT_LT(std::abs(v.z()), 0.003);
}

TEST(Poisson, TheTankSurfaceAtSmallScaleIsWithinTheNoise) {
  SceneSpec spec;
  spec.texel_m = 0.02;  // the albedo is not needed
  Scene scene = MakeScene(spec);
  // The board and its rocks (1.22 m x 2.14 m), above the tank floor at z = 0: an open surface.
  std::erase_if(scene.mesh.faces, [&](const Eigen::Vector3i& f) {
    return std::min({scene.mesh.vertices[f[0]].z(), scene.mesh.vertices[f[1]].z(),
                     scene.mesh.vertices[f[2]].z()}) < 0.01;
  });
  SurfaceSampling sampling;
  sampling.spacing = 0.02;
  sampling.noise = 0.001;
  const PointCloud cloud = SampleOrientedPoints(scene.mesh, sampling);
  const TriangleMesh mesh = Mesh(cloud);
  Model truth;
  static_cast<TriangleMesh&>(truth) = scene.mesh;
  const TriangleSurface surface(truth);
  const std::vector<SurfaceHit> hits = surface.Closest(mesh.vertices);
  double sum = 0, worst = 0;
  for (const SurfaceHit& h : hits) {
    sum += h.distance;
    worst = std::max(worst, h.distance);
  }
  std::printf("tank board at 2 cm: %zu points, %zu faces, mean %.5f m, max %.5f m\n", cloud.size(),
              mesh.faces.size(), sum / hits.size(), worst);
  // Poisson rounds the rocks' edges at this spacing; the worst vertex overhangs the board's
  // edge by at most what distance trimming allows: 2 scales (4 cm) from the last sample. (At
  // the benchmark's 2 mm spacing that is 4 mm.)
  EXPECT_LT(sum / hits.size(), 0.002);
  EXPECT_LT(worst, 2 * sampling.spacing + 0.003);
  EXPECT_GT(mesh.faces.size(), 10000u);
}

}  // namespace
}  // namespace benthic
