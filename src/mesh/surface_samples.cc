// Oriented samples of a known surface, for exact test inputs (surface_samples.h).
#include "benthic/mesh/surface_samples.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "benthic/core/error.h"

namespace benthic {

PointCloud SampleOrientedPoints(const TriangleMesh& mesh, const SurfaceSampling& sampling) {
  std::vector<double> cumulative(mesh.faces.size());
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Eigen::Vector3i& t = mesh.faces[f];
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                      .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                      .norm();
    cumulative[f] = area;
  }
  Ensure(area > 0 && sampling.spacing > 0, "surface samples: a mesh without area");
  const auto count = static_cast<std::size_t>(std::llround(area / (sampling.spacing * sampling.spacing)));
  std::mt19937_64 rng(sampling.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  PointCloud cloud;
  cloud.positions.reserve(count);
  cloud.normals.reserve(count);
  if (mesh.HasColour()) cloud.colours.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto f = static_cast<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), uniform(rng) * area) -
        cumulative.begin());
    const Eigen::Vector3i& t = mesh.faces[std::min(f, mesh.faces.size() - 1)];
    double a = uniform(rng), b = uniform(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d& p0 = mesh.vertices[t[0]];
    const Eigen::Vector3d normal =
        (mesh.vertices[t[1]] - p0).cross(mesh.vertices[t[2]] - p0).normalized();
    const double offset = sampling.noise > 0 ? sampling.noise * gauss(rng) : 0.0;
    cloud.positions.push_back(p0 + a * (mesh.vertices[t[1]] - p0) + b * (mesh.vertices[t[2]] - p0) +
                              offset * normal);
    cloud.normals.push_back(normal.cast<float>());
    if (mesh.HasColour()) {
      cloud.colours.push_back(static_cast<float>(1 - a - b) * mesh.colours[t[0]] +
                              static_cast<float>(a) * mesh.colours[t[1]] +
                              static_cast<float>(b) * mesh.colours[t[2]]);
    }
  }
  cloud.scales.assign(count, static_cast<float>(sampling.spacing));
  cloud.confidences.assign(count, 1.0f);
  return cloud;
}

}  // namespace benthic
