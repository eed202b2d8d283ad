#pragma once
// The figures benthic-sfm prints and stores for a model.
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
  // Stereo: the mean distance between the left and right camera centres of each frame, and the
  // rig's calibrated baseline: equal in a metric model.
  double mean_baseline_m = 0;
  double calibrated_baseline_m = 0;
};

// Reprojection errors are computed from the model's cameras and poses.
ModelStatistics ComputeStatistics(const Reconstruction& model);
std::string StatisticsJson(const ModelStatistics& stats);

}  // namespace benthic
