#pragma once
// The steps of the incremental mapper on a MapState (internal to the sfm module).
#include <set>

#include "benthic/sfm/bundle_adjustment.h"
#include "benthic/sfm/incremental_mapper.h"
#include "benthic/sfm/triangulation.h"
#include "map_state.h"

namespace benthic {

// triangulation.cc
// A point for `track` from its elements in registered images: all of them when they fit,
// otherwise the largest set that fits one two-view start. False when none passes the checks.
bool TriangulateTrack(MapState& state, int track, const TriangulationOptions& options);
// After `frame` is registered: its elements join the points they fit, and its tracks without a
// point are triangulated. Returns the number of new points.
int TriangulateFrame(MapState& state, FrameId frame, const TriangulationOptions& options);
// Every track without a point, again (after bundle adjustment has moved the cameras).
int RetriangulateAll(MapState& state, const TriangulationOptions& options);
// Removes observations above the error limit and points left with fewer than two observations
// or too little angle; only points seen by `frames` when that is not empty. Returns the number
// of observations removed.
int FilterPoints(MapState& state, const TriangulationOptions& options,
                 const std::set<FrameId>& frames = {});

// registration.cc
// Registers `frame` from the 2D-3D correspondences of its images: PnP with RANSAC on the
// sensor with the most, then a refinement of the rig pose with every sensor's inliers. False
// (and the frame left unregistered) when too few inliers remain.
bool RegisterFrame(MapState& state, FrameId frame, const RegistrationOptions& options);

// bundle_adjustment.cc
// Adjusts the poses of `variable` frames and the points they see (every observation of those
// points counts; other frames stay fixed, as does state.gauge_frame).
BundleReport BundleAdjust(MapState& state, const std::set<FrameId>& variable,
                          const BundleOptions& options);

// self_calibration.cc
// Which parameters of the guessed cameras move at this point of the model's growth: the focal
// lengths from focal_min_frames frames, k1, k2 (and the principal points, when asked) from
// distortion_min_points points (sfm/self_calibration.h).
void SetSelfCalibrationStage(const MapState& state, const MapperOptions& o, BundleOptions& bundle);
// After mapping: the self-calibrated cameras' values with their deviations, and the check of
// the given calibrations (each on a copy of the model; the model is not changed). Logged.
IntrinsicsReport ReportIntrinsics(const MapState& state, const MapperOptions& o);

}  // namespace benthic
