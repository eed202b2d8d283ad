#pragma once
// Self-calibration of guessed cameras and the check of given calibrations (docs/sfm.md,
// "Self-calibration" and "The calibration check").
//
// A camera whose intrinsics are a guess (core/intrinsics_source.h; every camera with
// --self-calibrate) is calibrated by bundle adjustment itself, without a prior, in stages as
// the model grows: the focal length once the model has `focal_min_frames` frames (two views
// hardly constrain it), k1, k2, p1, p2 once it has `distortion_min_points` points, and the
// principal point with them when asked. After mapping, each such camera's parameters get a
// standard deviation from the covariance of a bundle adjustment of the model, and a parameter
// whose deviation is above its limit is reported as not constrained by the data (the log and
// statistics.json), with how much of the image the observations cover.
//
// A camera with a given calibration is checked instead: a bundle adjustment of a copy of the
// model with that camera's focal length free (everything else as mapped) gives the focal length
// the data prefers, its standard deviation and the reprojection error with it; when it differs
// from the calibration's by more than `check_tolerance` and by more than 3 standard
// deviations, a warning names the camera (e.g. an in-air calibration used
// under water, whose focal length is about a quarter short).
#include <string>
#include <vector>

#include "benthic/core/ids.h"

namespace benthic {

struct SelfCalibrationOptions {
  bool all = false;                   // --self-calibrate: every camera, calibrated or not
  int focal_min_frames = 3;           // the focal length moves once the model has this many frames
  int distortion_min_points = 500;    // k1, k2, p1, p2 move once the model has this many points
  bool principal_point = false;       // also the principal point (with the distortion)
  double max_focal_std = 0.01;        // relative standard deviation above which f is unconstrained
  double max_distortion_std = 0.02;   // standard deviation above which k1, k2, p1 or p2 is
  double max_principal_point_std_px = 2;  // standard deviation (px) above which cx or cy is
  int covariance_points = 3000;       // points in the covariance's adjustment (spread evenly)
  bool check = true;                  // check the given calibrations against the data
  double check_tolerance = 0.03;      // relative focal length difference that warns
};

// A self-calibrated camera after mapping.
struct SelfCalibrationResult {
  CameraId camera_id;
  double initial_focal_px = 0;        // the guess
  double focal_px = 0, focal_std_px = 0;
  double cx = 0, cy = 0, cx_std_px = 0, cy_std_px = 0;  // std 0: held
  double k1 = 0, k2 = 0, k1_std = 0, k2_std = 0;        // std 0: held
  double p1 = 0, p2 = 0, p1_std = 0, p2_std = 0;
  double coverage = 0;                // fraction of a 10 x 10 grid of image cells observed
  bool covariance = false;            // false: the covariance is singular (nothing constrained)
  std::vector<std::string> unconstrained;  // "focal", "k1", "k2", "p1", "p2", "cx", "cy"
};

// A given calibration against the data.
struct CalibrationCheckResult {
  CameraId camera_id;
  double focal_px = 0;                // the calibration's fx
  double preferred_focal_px = 0;      // with the focal length free
  double preferred_focal_std_px = 0;  // its standard deviation (inf: not constrained)
  bool conclusive = false;            // 3 x that deviation below the tolerance
  double focal_change = 0;            // preferred / given - 1
  double error_px = 0;                // mean reprojection error with the calibration
  double preferred_error_px = 0;      // with the preferred focal length
  bool warn = false;                  // |focal_change| > check_tolerance, and the difference
                                      // above 3 x preferred_focal_std_px
};

struct IntrinsicsReport {
  std::vector<SelfCalibrationResult> self_calibration;
  std::vector<CalibrationCheckResult> checks;
};

}  // namespace benthic
