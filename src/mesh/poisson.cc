// The one translation unit of mesh that calls Open3D's screened Poisson (poisson.h).
#include "benthic/mesh/poisson.h"

#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"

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

double PoissonBytes(std::size_t points, double spacing, double cell) {
  constexpr double kBytesPerSurfaceCell = 2.5e3;
  return static_cast<double>(points) * (spacing / cell) * (spacing / cell) * kBytesPerSurfaceCell;
}

int AutomaticPoissonDepth(const PointCloud& cloud, double scale, double memory_bytes) {
  Ensure(cloud.HasScales() && cloud.size() > 0, "poisson: an automatic depth needs scales");
  std::vector<float> scales = cloud.scales;
  std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
  const double spacing = std::max<double>(scales[scales.size() / 2], 1e-9);
  const double cube = std::max(CubeSize(cloud, scale), spacing);
  const int matched = std::clamp(static_cast<int>(std::lround(std::log2(cube / spacing))), 5, 14);
  int depth = matched;
  while (depth > 5 && PoissonBytes(cloud.size(), spacing, cube / std::ldexp(1.0, depth)) > memory_bytes) {
    --depth;
  }
  if (depth < matched) {
    spdlog::info("mesh: poisson at depth {}, not {} (cells of the samples' spacing): depth {} "
                 "would need about {:.1f} GB, more than the {:.1f} GB allowed (half the "
                 "machine's memory; --depth sets it)", depth, matched, matched,
                 PoissonBytes(cloud.size(), spacing, cube / std::ldexp(1.0, matched)) / 1e9,
                 memory_bytes / 1e9);
  }
  return depth;
}

PoissonSurface ReconstructPoisson(const PointCloud& cloud, const PoissonOptions& options,
                                  int threads, ProgressSink& progress) {
  Ensure(cloud.HasNormals(), "poisson: the cloud has no normals");
  PoissonSurface out;
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGE_SIZE);
  out.depth = options.depth > 0 ? options.depth
                                : AutomaticPoissonDepth(cloud, options.scale, memory / 2);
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
