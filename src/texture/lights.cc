#include "benthic/texture/lights.h"

#include <algorithm>
#include <cmath>

namespace benthic {
namespace {

constexpr double kMinCos = 0.2;  // a light at the camera: the incidence's floor

}  // namespace

double LightPaths::TotalIrradiance() const {
  double sum = 0;
  for (int l = 0; l < count; ++l) sum += irradiance[l];
  return sum;
}

double LightPaths::MeanDistance() const {
  double sum = 0, weight = 0;
  for (int l = 0; l < count; ++l) {
    sum += irradiance[l] * distance[l];
    weight += irradiance[l];
  }
  return weight > 0 ? sum / weight : (count ? distance[0] : 0);
}

ViewLights LightsOfView(const RigLights& lights, const Rigid3d& world_from_rig) {
  ViewLights v;
  for (const Eigen::Vector3d& p : lights.positions) v.positions.push_back(world_from_rig * p);
  v.axis = world_from_rig.rotation * Eigen::Vector3d::UnitZ();
  v.beam_exponent = lights.beam_exponent;
  return v;
}

LightPaths LightPathsAt(const ViewLights& lights, const Eigen::Vector3d& camera_centre,
                        const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  LightPaths paths;
  const Eigen::Vector3d to_camera = camera_centre - point;
  const double d = to_camera.norm();
  // The normal turned towards the camera (a mesh may be oriented either way).
  const Eigen::Vector3d n = normal.dot(to_camera) >= 0 ? normal : Eigen::Vector3d(-normal);
  if (lights.positions.empty()) {
    paths.count = 1;
    paths.irradiance[0] = std::max(kMinCos, n.dot(to_camera) / d) / (d * d);
    paths.distance[0] = d;
    return paths;
  }
  for (const Eigen::Vector3d& light : lights.positions) {
    if (paths.count == kMaxLights) break;
    const Eigen::Vector3d to_light = light - point;
    const double r = to_light.norm();
    const double incidence = std::max(0.0, n.dot(to_light) / r);
    const double beam = std::max(0.0, -to_light.dot(lights.axis) / r);
    paths.irradiance[paths.count] =
        (lights.beam_exponent > 0 ? std::pow(beam, lights.beam_exponent) : 1.0) * incidence / (r * r);
    paths.distance[paths.count] = r;
    ++paths.count;
  }
  return paths;
}

}  // namespace benthic
