#include "benthic/camera/flat_port.h"

#include <Eigen/Geometry>
#include <cmath>

namespace benthic {

Eigen::Vector3d Refract(const Eigen::Vector3d& d, const Eigen::Vector3d& n, double n1, double n2) {
  const double ratio = n1 / n2;
  const double cos_in = d.dot(n);
  const double sin2_out = ratio * ratio * (1.0 - cos_in * cos_in);
  const double cos_out = std::sqrt(std::max(0.0, 1.0 - sin2_out));
  // The tangential part scales by n1 / n2; the normal part makes the result a unit vector.
  return (ratio * (d - cos_in * n) + cos_out * n).normalized();
}

PortRay RefractThroughFlatPort(const FlatPort& port, const Eigen::Vector3d& ray_in_air) {
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d in_air = ray_in_air.normalized();
  const Eigen::Vector3d inner = in_air * (port.distance_m / in_air.z());
  const Eigen::Vector3d in_glass = Refract(in_air, normal, 1.0, port.n_glass);
  const Eigen::Vector3d outer = inner + in_glass * (port.thickness_m / in_glass.z());
  return {outer, Refract(in_glass, normal, port.n_glass, port.n_water)};
}

}  // namespace benthic
