#pragma once
// Bundle adjustment with Ceres: the rig poses of the frames (one per frame; a stereo frame's
// right camera is right_from_left * rig_from_world) and the 3D points, minimising a robust
// (Cauchy) reprojection error. Intrinsics and right_from_left are held as calibrated unless
// asked for, and then a Gaussian prior keeps them near the calibration. The Schur complement
// solver eliminates the points: sparse Schur, or iterative Schur with a Schur-Jacobi
// preconditioner for large problems. Self-calibrated cameras' intrinsics move without a prior
// (sfm/self_calibration.h).
#include <array>
#include <map>
#include <set>

#include "benthic/core/ids.h"
#include "benthic/sfm/cost_functions.h"

namespace benthic {

struct BundleOptions {
  double loss_px = 1.0;            // scale of the Cauchy loss, pixels
  int max_iterations = 50;         // Levenberg-Marquardt iterations
  double function_tolerance = 1e-6;  // relative cost change that ends the iterations
  bool refine_intrinsics = false;  // adjust focal lengths and distortion (with a prior)
  double focal_prior = 0.005;      // prior sigma of a focal length, as a fraction of it
  double distortion_prior = 0.01;  // prior sigma of a distortion coefficient
  bool refine_rig = false;         // adjust right_from_left (with a prior)
  double rig_prior_m = 0.001;      // prior sigma of the baseline's components, metres
  double rig_prior_deg = 0.5;      // prior sigma of the rig's rotation, degrees
  int iterative_above = 500;       // frames above which the iterative Schur solver is used
  int threads = 1;                 // Ceres threads (1: runs repeat exactly)
  // An observation's residual is divided by max(1, its keypoint's scale / this): a keypoint
  // found at a coarse scale is located less well (0: every observation weighs the same).
  // docs/sfm.md says why the default is 1.
  double scale_sigma_px = 1;
  // Self-calibration: these cameras' focal lengths move freely (fy / fx held), and with the
  // flags their k1, k2, p1, p2 (when their model has them) and principal points; no prior.
  std::set<CameraId> self_calibrated;
  bool self_distortion = false;
  bool self_principal_point = false;
  bool covariance = false;  // the self-calibrated parameters' standard deviations
};

struct BundleReport {
  int frames = 0;     // frames adjusted
  int points = 0;     // points adjusted
  int residuals = 0;  // observations
  double initial_cost = 0, final_cost = 0;  // Ceres's (robust) cost, priors included
  int iterations = 0;
  bool converged = false;
  // With covariance: each self-calibrated camera's standard deviations (f cx cy k1 k2 p1 p2; 0 for a
  // parameter held), from the covariance scaled by the residuals' variance (at least
  // (0.1 px)^2); a camera is missing
  // when the covariance is singular (a free parameter the data do not constrain).
  std::map<CameraId, std::array<double, kSelfCalibrationSize>> self_calibration_std;
};

}  // namespace benthic
