#pragma once
// A flat-port underwater housing: the camera looks through a flat window (glass or acrylic)
// perpendicular to its optical axis, and every ray bends twice, air -> window -> water, by
// Snell's law (n1 sin a1 = n2 sin a2, the three rays in one plane with the window's normal).
// Rays then no longer meet in one centre, which a pinhole model can only approximate: this is
// what refraction-aware reconstruction has to undo.
#include <Eigen/Core>

namespace benthic {

struct FlatPort {
  double distance_m = 0.02;    // from the camera centre to the window's inner face, along the axis
  double thickness_m = 0.01;   // of the window
  double n_glass = 1.49;       // refractive index of the window (acrylic)
  double n_water = 1.34;       // of sea water (air is 1)
};

struct PortRay {
  Eigen::Vector3d origin;     // where the ray leaves the window into the water, camera frame
  Eigen::Vector3d direction;  // unit, in the water
};

// The ray through the housing of a camera ray in air (any length, z > 0). Total internal
// reflection cannot happen going into denser media, so every forward ray gets through.
PortRay RefractThroughFlatPort(const FlatPort& port, const Eigen::Vector3d& ray_in_air);

// Snell's law for a unit direction crossing an interface with unit normal `normal` (pointing
// along the ray) from index n1 to index n2.
Eigen::Vector3d Refract(const Eigen::Vector3d& direction, const Eigen::Vector3d& normal, double n1,
                        double n2);

}  // namespace benthic
