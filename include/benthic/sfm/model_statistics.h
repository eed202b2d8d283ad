#pragma once
// The figures benthic-sfm prints and stores for a model.
#include <map>
#include <string>

#include "benthic/model/reconstruction.h"

namespace benthic {

struct ModelStatistics {
  int images = 0;                   // registered images
  int frames = 0;                   // registered stereo frames (0 in a mono model)
  long long points = 0;
  long long observations = 0;
  double mean_track_length = 0;     // observations per point
  double mean_reprojection_px = 0;  // mean over observations
  // Stereo, means over the frames: the distance between the left and right camera centres, the
  // baseline of the model's rig (the calibrated one, unless --refine-rig refined it: equal to
  // the first in a model whose frames keep their rig), and the calibrated baseline from the
  // project (which --refine-rig never changes: the scale check compares the first with it).
  double mean_baseline_m = 0;
  double rig_baseline_m = 0;
  double calibrated_baseline_m = 0;
};

// Reprojection errors are computed from the model's cameras and poses; `calibrated` holds each
// rig's calibrated baseline (the project's rigs table), the model's rig where it lacks one.
ModelStatistics ComputeStatistics(const Reconstruction& model,
                                  const std::map<RigId, double>& calibrated = {});
std::string StatisticsJson(const ModelStatistics& stats);

}  // namespace benthic
