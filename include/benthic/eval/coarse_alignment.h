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

// gt_from_model from the matched cameras, scale 1 unless `free_scale`. When the centres span a
// plane (second singular value >= 5% of the first): Umeyama's fit minimising
// sum |c_gt - S c_model|^2. When they lie (nearly) on a line, a straight transect, the rotation
// about the line is not fixed by the centres: the rotation is then the chordal mean of the
// camera orientations and only scale and translation come from the centres (least squares).
// Throws BadInput when fewer than 2 cameras match or all sit in one place.
Sim3d FitCameraCentres(const std::vector<PosePair>& pairs, bool free_scale);

}  // namespace benthic
