#pragma once
// The exact cameras of a benthic-synth survey as a sparse model of the project benthic-init made
// from it: what a stage that needs cameras can be given in place of benthic-sfm's, so that it is
// judged on its own (texturing with the true mesh and poses, in tests and benchmarks).
//
// Each of the project's frames is matched to the survey's frame whose number its name (the
// pairing key, "0007") holds; its left image gets rig_from_world of gt/poses.txt and its right
// image right_from_left * rig_from_world, both with the intrinsics and distortion of
// gt/true_calibration.yaml (under the project's camera ids). The model has the rig and the
// frames, and no 3D points.
#include <string>

#include "benthic/core/project.h"
#include "benthic/model/reconstruction.h"

namespace benthic {

// BadInput naming the file for a missing or malformed gt/poses.txt or gt/true_calibration.yaml, a
// project frame whose number is not in the poses, or a project without stereo frames.
Reconstruction TruePoseModel(const Project& project, const std::string& survey_dir);

}  // namespace benthic
