// The one translation unit of mesh that calls Open3D's screened Poisson (poisson.h).
#include "benthic/mesh/poisson.h"

#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"

namespace benthic {

namespace {

// The reconstruction cube's side: `scale` times the cloud's largest extent (as Open3D sets it).
double CubeSize(const PointCloud& cloud, double scale) {
  Eigen::Vector3d lo = cloud.positions.front(), hi = lo;
  for (const Eigen::Vector3d& p : cloud.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return scale * (hi - lo).maxCoeff();
}

}  // namespace

double PoissonCellSize(const PointCloud& cloud, double scale, int depth) {
  return cloud.size() == 0 ? 0.0 : CubeSize(cloud, scale) / std::ldexp(1.0, depth);
}

int AutomaticPoissonDepth(const PointCloud& cloud, double scale) {
  Ensure(cloud.HasScales() && cloud.size() > 0, "poisson: an automatic depth needs scales");
  std::vector<float> scales = cloud.scales;
  std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
  const double cell = std::max<double>(scales[scales.size() / 2], 1e-9);
  const double cube = std::max(CubeSize(cloud, scale), cell);
  return std::clamp(static_cast<int>(std::lround(std::log2(cube / cell))), 5, 14);
}

PoissonSurface ReconstructPoisson(const PointCloud& cloud, const PoissonOptions& options,
                                  int threads, ProgressSink& progress) {
  Ensure(cloud.HasNormals(), "poisson: the cloud has no normals");
  PoissonSurface out;
  out.depth = options.depth > 0 ? options.depth : AutomaticPoissonDepth(cloud, options.scale);
  out.cell = PoissonCellSize(cloud, options.scale, out.depth);
  Progress step(progress, "mesh", "screened Poisson (depth " + std::to_string(out.depth) + ")", 1);
  open3d::geometry::PointCloud points;
  points.points_ = cloud.positions;
  points.normals_.reserve(cloud.size());
  for (const Eigen::Vector3f& n : cloud.normals) points.normals_.push_back(n.cast<double>());
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Warning);
  auto [mesh, densities] = open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
      points, static_cast<std::size_t>(out.depth), 0.0f, static_cast<float>(options.scale),
      options.linear_fit, threads > 0 ? threads : -1);
  points.Clear();
  out.mesh.vertices = std::move(mesh->vertices_);
  out.mesh.faces = std::move(mesh->triangles_);
  out.densities = std::move(densities);
  Ensure(out.densities.size() == out.mesh.vertices.size(), "poisson: one density per vertex");
  step.Advance();
  return out;
}

}  // namespace benthic
