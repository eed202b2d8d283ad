// Exact distances through the AABB tree against closed forms, and against CGAL's own
// Hausdorff estimate (Polygon_mesh_processing) on a test mesh.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <random>

#include "benthic/eval/sampling.h"
#include "benthic/eval/statistics.h"
#include "benthic/eval/surface.h"
#include "eval/shapes.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::vector<double> Distances(const TriangleSurface& surface,
                              const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> d;
  for (const SurfaceHit& hit : surface.Closest(points)) d.push_back(hit.distance);
  return d;
}

Mesh ToCgal(const Model& m) {
  std::vector<Kernel::Point_3> points;
  for (const auto& v : m.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& f : m.faces) polygons.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

TEST(Surface, MeshShiftedAlongItsNormalByOneCentimetre) {
  // A tilted plane: every sample of the shifted copy is 1 cm from the original.
  const Model flat = MakeGrid(40, 2.0, [](double, double) { return 0.0; });
  const Sim3d tilt = MakeSim(1, {1, 2, 0.5}, 35, {0.3, -0.2, 1.0});
  const Model gt = Moved(flat, tilt);
  const Eigen::Vector3d normal = tilt.rotation * Eigen::Vector3d::UnitZ();
  Sim3d shift;
  shift.translation = 0.01 * normal;
  const Model model = Moved(gt, shift);
  const SurfaceSamples samples = SampleSurface(model, 20000, 3);
  const ErrorStats s = Summarise(Distances(TriangleSurface(gt), samples.points));
  EXPECT_NEAR(s.mean, 0.01, 1e-6);
  EXPECT_NEAR(s.max, 0.01, 1e-6);
  EXPECT_LT(s.std, 1e-6);
  EXPECT_EQ(s.count, model.vertices.size() + 20000);
  std::printf("shifted plane: |mean - 0.01| = %.3g m, max %.9f m\n", std::abs(s.mean - 0.01), s.max);
}

TEST(Surface, SphereOfRadiusRPlusDAgainstRadiusR) {
  const double r = 0.5, d = 0.02;
  const Model gt = MakeSphere(r, 5);  // 20480 triangles
  Sim3d grow;
  grow.scale = (r + d) / r;
  const Model model = Moved(gt, grow);
  const TriangleSurface surface(gt);
  // The vertices of the larger sphere lie on it exactly, radially above a vertex of the smaller
  // one, whose tangent plane supports the inscribed mesh: the distance is d.
  const ErrorStats at_vertices = Summarise(Distances(surface, model.vertices));
  EXPECT_NEAR(at_vertices.mean, d, 1e-9);
  EXPECT_NEAR(at_vertices.max, d, 1e-9);
  EXPECT_NEAR(at_vertices.median, d, 1e-9);
  // Inside a face the distance is d h / r (h the face plane's distance from the centre), within
  // the mesh's sagitta of d.
  const SurfaceSamples samples = SampleSurface(model, 50000, 5);
  const ErrorStats all = Summarise(Distances(surface, samples.points));
  EXPECT_LE(all.max, d + 1e-12);
  EXPECT_NEAR(all.mean, d, 1e-5);
  std::printf("sphere: vertices |mean - d| = %.3g m; with area samples mean %.9f m (d = %g)\n",
              std::abs(at_vertices.mean - d), all.mean, d);
}

TEST(Surface, OneSidedAndSymmetricValuesAgreeWithCgalHausdorff) {
  const Model gt = MakeTerrain(60);
  Model model = MakeTerrain(45);  // another tessellation, then bumped
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0, 0.003);
  for (auto& v : model.vertices) v.z() += noise(rng);
  const Mesh gt_mesh = ToCgal(gt), model_mesh = ToCgal(model);
  const SurfaceSamples model_samples = SampleSurface(model, 150000, 1);
  const SurfaceSamples gt_samples = SampleSurface(gt, 150000, 2);
  const double ours_model_to_gt = Summarise(Distances(TriangleSurface(gt), model_samples.points)).max;
  const double ours_gt_to_model = Summarise(Distances(TriangleSurface(model), gt_samples.points)).max;
  const double ours = std::max(ours_model_to_gt, ours_gt_to_model);
  const auto density = CGAL::parameters::number_of_points_per_area_unit(150000);
  const double cgal_model_to_gt =
      PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(model_mesh, gt_mesh, density);
  const double cgal_gt_to_model =
      PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(gt_mesh, model_mesh, density);
  const double cgal = PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      model_mesh, gt_mesh, density, density);
  // Both are maxima of exact distances over samples (vertices included): lower bounds of the
  // true value that approach it as the sampling gets denser; they agree within 5%.
  EXPECT_NEAR(ours_model_to_gt, cgal_model_to_gt, 0.05 * cgal_model_to_gt);
  EXPECT_NEAR(ours_gt_to_model, cgal_gt_to_model, 0.05 * cgal_gt_to_model);
  EXPECT_NEAR(ours, cgal, 0.05 * cgal);
  EXPECT_NEAR(cgal, std::max(cgal_model_to_gt, cgal_gt_to_model), 0.05 * cgal);
  // Over the same points the one-sided maxima are exact: CGAL's max_distance_to_triangle_mesh.
  const auto cgal_max = [](const std::vector<Eigen::Vector3d>& points, const Mesh& mesh) {
    std::vector<Kernel::Point_3> cgal_points;
    for (const auto& v : points) cgal_points.emplace_back(v.x(), v.y(), v.z());
    return PMP::max_distance_to_triangle_mesh<CGAL::Sequential_tag>(cgal_points, mesh);
  };
  EXPECT_NEAR(ours_model_to_gt, cgal_max(model_samples.points, gt_mesh), 1e-12);
  EXPECT_NEAR(ours_gt_to_model, cgal_max(gt_samples.points, model_mesh), 1e-12);
  std::printf("Hausdorff model->gt ours %.6f CGAL %.6f; gt->model ours %.6f CGAL %.6f; symmetric "
              "ours %.6f CGAL %.6f\n", ours_model_to_gt, cgal_model_to_gt, ours_gt_to_model,
              cgal_gt_to_model, ours, cgal);
}

TEST(Surface, ClosestPointLiesOnTheNamedFace) {
  const Model gt = MakeTerrain(20);
  const TriangleSurface surface(gt);
  const SurfaceHit hit = surface.Closest(Eigen::Vector3d(0.41, 0.52, 0.3));
  ASSERT_GE(hit.face, 0);
  const Eigen::Vector3i f = gt.faces[hit.face];
  const Eigen::Vector3d n = surface.FaceNormal(hit.face);
  EXPECT_NEAR(n.dot(hit.point - gt.vertices[f[0]]), 0, 1e-12);
  EXPECT_GT(n.z(), 0);  // counter-clockwise seen from above
}

TEST(Surface, DegenerateTrianglesAreSkippedAndAllDegenerateIsRefused) {
  Model m;
  m.path = "flat.ply";
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 1, 3}};
  EXPECT_NEAR(TriangleSurface(m).Closest(Eigen::Vector3d(0.2, 0.2, 0.5)).distance, 0.5, 1e-12);
  m.faces = {{0, 1, 2}};
  EXPECT_NE(BadInputMessage([&] { TriangleSurface s(m); }).find("flat.ply"), std::string::npos);
}

TEST(PointCloudIndex, NearestNeighbourIsExact) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> cloud(2000), queries(300);
  for (auto& p : cloud) p = {u(rng), u(rng), u(rng)};
  for (auto& q : queries) q = {u(rng), u(rng), u(rng)};
  const std::vector<SurfaceHit> hits = PointCloudIndex(cloud).Nearest(queries);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    double best = 1e9;
    for (const auto& p : cloud) best = std::min(best, (p - queries[i]).norm());
    EXPECT_DOUBLE_EQ(hits[i].distance, best);
    EXPECT_EQ(cloud[hits[i].vertex], hits[i].point);
  }
}

}  // namespace
}  // namespace benthic
