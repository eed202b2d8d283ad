#pragma once
// Global registration when nothing else is known: Open3D's FPFH features and its RANSAC over
// feature matches (pipelines::registration), on voxel-downsampled points of both sides.
// FPFH is not scale invariant: the model's scale must be near the ground truth's (a stereo
// model); a mono model needs --init poses or a file.
#include <cstdint>
#include <vector>

#include "benthic/eval/similarity.h"

namespace benthic {

struct GlobalRegistrationOptions {
  double voxel = 0;           // metres; 0: 1/100 of the ground truth's bounding-box diagonal
  std::uint64_t seed = 1;     // RANSAC's random seed
  int max_iterations = 200000;
};

struct GlobalRegistrationResult {
  Sim3d gt_from_model;
  double fitness = 0;         // the fraction of model points with a partner within 1.5 voxels
  double inlier_rmse = 0;
  double voxel = 0;
};

// Throws BadInput when RANSAC finds no transform (no overlap).
GlobalRegistrationResult RegisterGlobally(const std::vector<Eigen::Vector3d>& model_points,
                                          const std::vector<Eigen::Vector3d>& gt_points,
                                          const GlobalRegistrationOptions& options);

}  // namespace benthic
