#pragma once
// Multi-view triangulation of a track from normalised camera rays: the linear (DLT) estimate
// from all rays, with the checks structure from motion needs (in front of every camera, small
// reprojection error, enough angle between the rays).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/rigid3d.h"

namespace benthic {

struct TriangulationOptions {
  double max_error_px = 4;     // largest reprojection error of an observation
  double min_angle_deg = 1.5;  // smallest largest angle between two rays of a point
};

// The point that best fits rays (x, y, 1) seen from cameras cam_from_world[i], by the DLT
// (least squares on the cross-product constraints); nullopt with fewer than two rays or a
// degenerate system.
std::optional<Eigen::Vector3d> TriangulateRays(const std::vector<Rigid3d>& cam_from_world,
                                               const std::vector<Eigen::Vector3d>& rays);

}  // namespace benthic
