#pragma once
// Coarse alignment of the model to the ground truth: a 4x4 matrix from a file, or a
// similarity fitted to matched camera centres (Eigen::umeyama). Global registration from
// geometric features is in global_registration.h.
#include <string>
#include <vector>

#include "benthic/eval/poses.h"
#include "benthic/eval/similarity.h"

namespace benthic {

// A text file of 16 numbers (row-major gt_from_model; `#` comments allowed) that form a
// similarity. Throws BadInput naming the file otherwise.
Sim3d ReadTransformFile(const std::string& path);

// gt_from_model minimising sum |c_gt - S c_model|^2 over the matched cameras (Umeyama); scale
// 1 unless `free_scale`. Throws BadInput when fewer than 3 cameras match or they are collinear.
Sim3d FitCameraCentres(const std::vector<PosePair>& pairs, bool free_scale);

}  // namespace benthic
