#pragma once
// Incremental structure from motion over frames (one pose per frame; see correspondences.h).
//
// The steps, in order:
//   1. a start: stereo mode: the best-connected frame with its stereo points (metric through
//      the calibrated baseline); mono mode: the pair of images with the most verified matches
//      among those with enough parallax, posed by its verified relative pose (unit baseline)
//   2. repeatedly, the unregistered frame that sees the most triangulated points is registered
//      by PnP with RANSAC on its best sensor, then a refinement of the rig pose with both
//      sensors; its tracks are triangulated (all observations, angle and reprojection checks);
//      a local bundle adjustment of it and its best-connected neighbours; outliers filtered
//   3. a global bundle adjustment whenever the model has grown by a fraction, and at the end,
//      each followed by filtering and re-triangulation
//   4. when frames remain that the model cannot reach, a new model starts from them
//   5. each model's guessed cameras (self-calibrated in the adjustments above, in stages) get
//      their deviations, and its given calibrations are checked (sfm/self_calibration.h)
// Registration uses PnP rather than aligning the frame's own stereo points to the model: the
// reprojection error is what bundle adjustment minimises, and stereo depth errors grow with the
// square of the range, so 3D-3D alignment would weight the worst-measured direction most.
#include <functional>
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/sfm/bundle_adjustment.h"
#include "benthic/sfm/correspondences.h"
#include "benthic/model/reconstruction.h"
#include "benthic/sfm/self_calibration.h"
#include "benthic/sfm/tracks.h"
#include "benthic/sfm/triangulation.h"

namespace benthic {

struct RegistrationOptions {
  int min_inliers = 20;          // fewest 2D-3D inliers that register a frame
  double max_error_px = 4;       // RANSAC and inlier threshold, pixels
  int ransac_iterations = 2000;  // PnP RANSAC iterations
  double confidence = 0.9999;    // PnP RANSAC confidence
  int seed = 0;                  // shuffles the correspondences before RANSAC (OpenCV's own
                                 // generator always starts from the same state)
};

struct MapperOptions {
  RegistrationOptions registration;
  TriangulationOptions triangulation;
  BundleOptions bundle;
  int init_min_points = 50;          // fewest points of a start
  double init_min_angle_deg = 4;     // mono: least median angle of a two-view start
  int local_frames = 6;              // neighbours adjusted with each new frame
  // Relative cost change that ends the bundle adjustments while the model grows (the local ones
  // and the periodic global ones); a model's last global adjustment ends at
  // bundle.function_tolerance. docs/sfm.md says why it is looser.
  double interim_tolerance = 1e-5;
  double global_growth = 1.25;       // global bundle adjustment when the model grows this much
  int max_attempts = 3;              // registration attempts of a frame
  int max_models = 20;               // models started before giving up on the rest
  int min_model_frames = 2;          // smaller models are dropped
  SelfCalibrationOptions self_calibration;  // guessed cameras, and the check of given ones
};

struct MapperModel {
  Reconstruction model;
  std::vector<FrameId> unregistered;  // frames of the input not in this model
  IntrinsicsReport intrinsics;        // self-calibration and the calibration check
};

// Every model found, the largest first. BadInput when no start can be found (too few matches;
// in mono mode no image pair with enough parallax, e.g. a camera that only rotated).
std::vector<MapperModel> RunMapper(const SfmInput& input, const Tracks& tracks,
                                   const MapperOptions& options,
                                   ProgressSink& progress = NoProgress());

}  // namespace benthic
