#pragma once
// Fine alignment: robust point-to-plane ICP of model points onto the ground-truth surface, with
// an optional free scale (a similarity). Our own (Open3D has no point-to-plane with scale):
//
//   each iteration, x_i = gt_from_model * p_i, q_i = the closest point of x_i on the surface,
//   n_i = the normal of q_i's triangle, r_i = n_i . (x_i - q_i);
//   pairs farther than `max_distance` are dropped; the rest get Cauchy weights
//   w_i = 1 / (1 + (r_i / (c sigma))^2), sigma = 1.4826 median|r| (c = 2.385);
//   the update x -> (1 + ds)(I + [w]x)(x - m) + m + dt (m = the points' centroid) minimises
//   sum w_i (r_i + J_i [w dt ds])^2, J_i = [(x_i - m) x n_i, n_i, n_i . (x_i - m)];
//   ds = 0 for a fixed scale. Stops when the update moves no point by more than `tolerance`
//   (relative to the points' spread) or after `max_iterations`.
#include <vector>

#include "benthic/eval/similarity.h"
#include "benthic/eval/surface.h"

namespace benthic {

struct IcpOptions {
  bool free_scale = false;     // also estimate a scale (mono models)
  int max_iterations = 60;     // at most this many linearisations
  double max_distance = 0.1;   // metres; farther pairs are no correspondence
  double tolerance = 1e-6;     // stop when the largest point motion / spread falls below this
  ProgressSink* progress = nullptr;  // reports iterations (step "icp") when given
};

struct IcpResult {
  Sim3d gt_from_model;
  int iterations = 0;
  bool converged = false;
  std::size_t correspondences = 0;  // pairs within max_distance at the end
  double rms_residual = 0;          // point-to-plane, over those pairs, metres
};

// Throws BadInput ("no overlap after alignment") when fewer than 1% of the points (or fewer
// than 10) lie within max_distance of the surface at the start or at any iteration.
IcpResult RefineAlignment(const TriangleSurface& gt, const std::vector<Eigen::Vector3d>& points,
                          const Sim3d& initial, const IcpOptions& options);

}  // namespace benthic
