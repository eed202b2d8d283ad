#pragma once
// The survey's lights, as the water model sees them (water_compensation.h): each surface point is
// lit by the rig's lights through the water, so the light's path to it, not only the view's,
// is attenuated. Lights beside the camera (the default) make the light's path the view's; lights
// half a metre away do not: across an image the two paths change differently, and a fit that
// took them equal would find the wrong attenuation (measured on benthic-synth's tank, whose two
// lights sit 0.25 m and 0.5 m from the left camera: 0.18 instead of 0.31 per metre between
// red and green).
//
// A light at position L (rig frame: the left camera's, metres) pointing along the rig's +z
// lights a point p with normal n (turned towards the camera) with
//   E = cos^m(angle of p - L off the axis) max(0, n . (L - p) / r) / r^2,   r = |L - p|
// (beam exponent m; intensities equal). With no lights given, one light at each camera's centre:
// E = cos(theta) / d^2 (at least 0.2 / d^2) and r = d.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/rigid3d.h"

namespace benthic {

struct RigLights {
  std::vector<Eigen::Vector3d> positions;  // rig frame, metres; empty: a light at each camera
  double beam_exponent = 0;                // m; 0: no beam pattern (the falloff takes it)
};

inline constexpr int kMaxLights = 8;

// What the lights do at one point: each light's irradiance (up to its intensity) and distance.
struct LightPaths {
  int count = 0;
  std::array<double, kMaxLights> irradiance{}, distance{};

  double TotalIrradiance() const;
  // The irradiance-weighted mean distance (the linear fit's light path).
  double MeanDistance() const;
};

// One view's lights in the world.
struct ViewLights {
  std::vector<Eigen::Vector3d> positions;  // world; empty: at the camera
  Eigen::Vector3d axis{0, 0, 1};           // world
  double beam_exponent = 0;
};

// `world_from_rig` places the rig of the view (for a right image, the frame's left camera).
ViewLights LightsOfView(const RigLights& lights, const Rigid3d& world_from_rig);

// At `point` with unit normal `normal` (either orientation), seen from `camera_centre`.
LightPaths LightPathsAt(const ViewLights& lights, const Eigen::Vector3d& camera_centre,
                        const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

}  // namespace benthic
