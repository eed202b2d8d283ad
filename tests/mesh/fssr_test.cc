// FSSR on exact clouds: a sampled sphere (vertices on it, closed with every edge shared by two
// faces, normals outward), a plane with a hole (vertices on the plane, no surface left in the
// hole), a plane sampled at two scales (no crack at the change, finer faces on the fine half),
// two colours (pure away from the border, mixed across it), bad input, the same mesh for any
// thread count.
#include "benthic/mesh/fssr.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "mesh/mesh_checks.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using ::testing::HasSubstr;
using testing::BadInputMessage;
using testing::CountEdges;
using testing::EulerCharacteristic;
using testing::SignedVolume6;

const Eigen::Vector3d kCentre(0.3, -0.2, 1.1);
constexpr double kRadius = 0.1, kSphereScale = 0.005;

// A Fibonacci lattice on the sphere: about one point per scale squared, normals outward.
PointCloud SphereCloud() {
  PointCloud cloud;
  const int n = static_cast<int>(4 * M_PI * kRadius * kRadius / (kSphereScale * kSphereScale));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2 * i + 1.0) / n, r = std::sqrt(1 - z * z);
    const double phi = i * M_PI * (3 - std::sqrt(5.0));
    const Eigen::Vector3d d(r * std::cos(phi), r * std::sin(phi), z);
    cloud.positions.push_back(kCentre + kRadius * d);
    cloud.normals.push_back(d.cast<float>());
    cloud.scales.push_back(kSphereScale);
  }
  return cloud;
}

// The tilted plane through the origin with this normal.
const Eigen::Vector3d kPlaneNormal = Eigen::Vector3d(0.3, -0.2, 1).normalized();

// A square grid of the plane (half-side `half`, spacing h, scale h) in its own frame, skipping
// the points for which `skip` holds (their in-plane coordinates).
PointCloud PlaneCloud(double half, double h, const std::function<bool(double, double)>& skip,
                      const std::function<double(double)>& spacing_at = nullptr) {
  const Eigen::Vector3d e1 = kPlaneNormal.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d e2 = kPlaneNormal.cross(e1);
  PointCloud cloud;
  for (double a = -half; a <= half + 1e-12;) {
    const double step = spacing_at ? spacing_at(a) : h;
    for (double b = -half; b <= half + 1e-12; b += step) {
      if (skip && skip(a, b)) continue;
      cloud.positions.push_back(a * e1 + b * e2);
      cloud.normals.push_back(kPlaneNormal.cast<float>());
      cloud.scales.push_back(static_cast<float>(step));
    }
    a += step;
  }
  return cloud;
}

double PlaneDistance(const Eigen::Vector3d& p) { return kPlaneNormal.dot(p); }
// In-plane coordinates along e1 (the direction the two-scale and two-colour planes change along)
// and e2.
double AlongE1(const Eigen::Vector3d& p) {
  return kPlaneNormal.cross(Eigen::Vector3d::UnitY()).normalized().dot(p);
}
double AlongE2(const Eigen::Vector3d& p) {
  return kPlaneNormal.cross(kPlaneNormal.cross(Eigen::Vector3d::UnitY()).normalized()).dot(p);
}

TEST(Fssr, SphereIsClosedOnTheTrueRadiusWithOutwardNormals) {
  FssrStats stats;
  const TriangleMesh mesh = ReconstructFssr(SphereCloud(), {}, NoProgress(), &stats);
  ASSERT_GT(mesh.faces.size(), 1000u);
  double worst = 0;
  for (const Eigen::Vector3d& v : mesh.vertices) worst = std::max(worst, std::abs((v - kCentre).norm() - kRadius));
  EXPECT_LT(worst, 0.05 * kSphereScale);  // measured 0.031 scales (the zero set's own bias)
  const auto edges = CountEdges(mesh.faces);
  EXPECT_EQ(edges.shared_by_two, edges.edges);
  EXPECT_EQ(edges.degenerate, 0u);
  EXPECT_EQ(EulerCharacteristic(mesh.faces), 2);
  EXPECT_GT(SignedVolume6(mesh.vertices, mesh.faces), 0);
  ASSERT_TRUE(mesh.HasNormals());
  ASSERT_TRUE(mesh.HasConfidences());
  EXPECT_FALSE(mesh.HasColour());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_GT(mesh.normals[i].cast<double>().dot((mesh.vertices[i] - kCentre).normalized()), 0.95);
    EXPECT_GE(mesh.confidences[i], 1.0f);
  }
  EXPECT_EQ(stats.samples, SphereCloud().size());
}

TEST(Fssr, PlaneWithAHoleKeepsNoSurfaceInTheHole) {
  constexpr double h = 0.004, hole = 0.03;
  const PointCloud cloud = PlaneCloud(0.1, h, [](double a, double b) { return std::hypot(a, b) < hole; });
  FssrStats stats;
  const TriangleMesh mesh = ReconstructFssr(cloud, {}, NoProgress(), &stats);
  ASSERT_GT(mesh.faces.size(), 1000u);
  EXPECT_LT(stats.faces, stats.faces_before_confidence);
  double worst = 0, innermost = 1;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    worst = std::max(worst, std::abs(PlaneDistance(v)));
    innermost = std::min(innermost, (v - PlaneDistance(v) * kPlaneNormal).norm());
  }
  EXPECT_LT(worst, 0.01 * h);                  // measured 0.004 h
  EXPECT_GT(innermost, hole - 1.5 * h);        // measured 1.24 h inside the rim
  EXPECT_LT(innermost, hole);  // the surface stops near the hole's rim
  for (const Eigen::Vector3f& n : mesh.normals) EXPECT_GT(n.cast<double>().dot(kPlaneNormal), 0.99);
}

TEST(Fssr, PlaneAtTwoScalesHasNoCrackAndFinerFacesOnTheFineHalf) {
  constexpr double fine = 0.002, coarse = 0.008;
  const PointCloud cloud = PlaneCloud(0.1, fine, nullptr, [](double a) { return a < 0 ? fine : coarse; });
  const TriangleMesh mesh = ReconstructFssr(cloud, {}, NoProgress());
  const auto edges = CountEdges(mesh.faces);
  EXPECT_EQ(edges.more, 0u);
  EXPECT_EQ(edges.unmatched, edges.boundary);
  EXPECT_EQ(edges.degenerate, 0u);
  // Boundary edges only along the plane's outer border, none where the scale changes.
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d c = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3;
    EXPECT_LT(std::abs(PlaneDistance(c)), 0.1 * (AlongE1(c) < 0 ? fine : coarse));
  }
  std::size_t boundary_near_change = 0;
  std::map<std::pair<int, int>, int> uses;
  for (const Eigen::Vector3i& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3])}];
  for (const auto& [e, n] : uses) {
    const Eigen::Vector3d m = (mesh.vertices[e.first] + mesh.vertices[e.second]) / 2;
    if (n == 1 && std::abs(AlongE1(m)) < 0.05 && std::abs(AlongE2(m)) < 0.07) ++boundary_near_change;
  }
  EXPECT_EQ(boundary_near_change, 0u);
  double fine_length = 0, coarse_length = 0;
  int fine_count = 0, coarse_count = 0;
  for (const auto& [e, n] : uses) {
    const Eigen::Vector3d m = (mesh.vertices[e.first] + mesh.vertices[e.second]) / 2;
    const double length = (mesh.vertices[e.first] - mesh.vertices[e.second]).norm();
    if (AlongE1(m) < -0.03) fine_length += length, ++fine_count;
    if (AlongE1(m) > 0.03) coarse_length += length, ++coarse_count;
  }
  ASSERT_GT(fine_count, 0);
  ASSERT_GT(coarse_count, 0);
  EXPECT_GT(coarse_length / coarse_count, 3 * fine_length / fine_count);
}

TEST(Fssr, ColoursArePureAwayFromTheBorderAndMixedAcrossIt) {
  constexpr double h = 0.004;
  PointCloud cloud = PlaneCloud(0.06, h, nullptr);
  for (const Eigen::Vector3d& p : cloud.positions) {
    cloud.colours.push_back(AlongE1(p) < 0 ? Eigen::Vector3f(1, 0, 0) : Eigen::Vector3f(0, 0, 1));
  }
  const TriangleMesh mesh = ReconstructFssr(cloud, {}, NoProgress());
  ASSERT_TRUE(mesh.HasColour());
  int mixed = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3f& c = mesh.colours[i];
    const double a = AlongE1(mesh.vertices[i]);
    EXPECT_NEAR(c.x() + c.z(), 1.0f, 1e-5);
    EXPECT_EQ(c.y(), 0.0f);
    if (a < -4.5 * h) {
      EXPECT_NEAR(c.x(), 1.0f, 1e-6);
    }
    if (a > 4.5 * h) {
      EXPECT_NEAR(c.z(), 1.0f, 1e-6);
    }
    if (std::abs(a) < 0.5 * h) {
      EXPECT_GT(c.x(), 0.05f);
      EXPECT_GT(c.z(), 0.05f);
      ++mixed;
    }
  }
  EXPECT_GT(mixed, 10);
}

TEST(Fssr, BadInputNamesWhatIsMissing) {
  EXPECT_THAT(BadInputMessage([] { ReconstructFssr(PointCloud{}, {}); }), HasSubstr("empty"));
  PointCloud no_normals = SphereCloud();
  no_normals.normals.clear();
  EXPECT_THAT(BadInputMessage([&] { ReconstructFssr(no_normals, {}); }), HasSubstr("normals"));
  PointCloud no_scales = SphereCloud();
  no_scales.scales.clear();
  EXPECT_THAT(BadInputMessage([&] { ReconstructFssr(no_scales, {}); }), HasSubstr("scale"));
  PointCloud unusable = SphereCloud();
  for (auto& n : unusable.normals) n.setZero();
  EXPECT_THAT(BadInputMessage([&] { ReconstructFssr(unusable, {}); }), HasSubstr("non-zero normal"));
  FssrOptions options;
  options.scale_factor = 0;
  EXPECT_THAT(BadInputMessage([&] { ReconstructFssr(SphereCloud(), options); }), HasSubstr("scale_factor"));
  options = {};
  options.min_confidence = -1;
  EXPECT_THAT(BadInputMessage([&] { ReconstructFssr(SphereCloud(), options); }), HasSubstr("min_confidence"));
}

TEST(Fssr, SameMeshForAnyThreadCount) {
  PointCloud cloud = SphereCloud();
  for (const Eigen::Vector3d& p : cloud.positions) cloud.colours.push_back((p - kCentre).cwiseAbs().cast<float>() * 5);
  TriangleMesh meshes[3];
  for (int threads = 1; threads <= 3; ++threads) {
    FssrOptions options;
    options.threads = threads;
    meshes[threads - 1] = ReconstructFssr(cloud, options);
  }
  for (int k = 1; k < 3; ++k) {
    EXPECT_EQ(meshes[k].vertices, meshes[0].vertices);
    EXPECT_EQ(meshes[k].faces, meshes[0].faces);
    EXPECT_EQ(meshes[k].colours, meshes[0].colours);
    EXPECT_EQ(meshes[k].confidences, meshes[0].confidences);
    EXPECT_EQ(meshes[k].normals, meshes[0].normals);
  }
}

}  // namespace
}  // namespace benthic
