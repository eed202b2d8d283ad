#include "benthic/camera/flat_port.h"

#include <gtest/gtest.h>

#include <cmath>

namespace benthic {
namespace {

double SinToAxis(const Eigen::Vector3d& d) { return d.head<2>().norm() / d.norm(); }

TEST(FlatPort, SnellsLawAtBothFacesAndTheRightExitPoint) {
  const FlatPort port;  // 20 mm to the window, 10 mm of acrylic, sea water
  for (double angle_deg : {0.0, 5.0, 20.0, 35.0, 50.0}) {
    const double a = angle_deg * 3.14159265358979 / 180;
    const Eigen::Vector3d in_air(std::sin(a) * 0.6, std::sin(a) * 0.8, std::cos(a));
    const PortRay out = RefractThroughFlatPort(port, 3.0 * in_air);  // any length
    EXPECT_NEAR(out.direction.norm(), 1.0, 1e-12);
    // Parallel faces: air to water overall, sin(water) = sin(air) / n_water.
    EXPECT_NEAR(SinToAxis(out.direction), std::sin(a) / port.n_water, 1e-12) << angle_deg;
    // In the plane of the incoming ray and the axis.
    EXPECT_NEAR(out.direction.x() * 0.8 - out.direction.y() * 0.6, 0.0, 1e-12);
    // The exit point: on the outer face, displaced by tan in air over the gap plus tan in the
    // window over its thickness.
    EXPECT_NEAR(out.origin.z(), port.distance_m + port.thickness_m, 1e-12);
    const double sin_glass = std::sin(a) / port.n_glass;
    const double radial = port.distance_m * std::tan(a) +
                          port.thickness_m * sin_glass / std::sqrt(1 - sin_glass * sin_glass);
    EXPECT_NEAR(out.origin.head<2>().norm(), radial, 1e-12) << angle_deg;
  }
}

TEST(FlatPort, TheAxisRayGoesStraightThrough) {
  const PortRay out = RefractThroughFlatPort({}, Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR((out.direction - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(out.origin.head<2>().norm(), 0.0, 1e-15);
}

TEST(Refract, SameIndexChangesNothing) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  EXPECT_NEAR((Refract(d, Eigen::Vector3d::UnitZ(), 1.3, 1.3) - d).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace benthic
