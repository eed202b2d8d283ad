#pragma once
// benthic-synth's ground-truth poses, gt/poses.txt: the true rig pose of every frame of a
// synthetic survey, written by benthic-synth and read by benthic-eval, the tests and the
// benchmarks. A text file:
//
//   # benthic-synth poses 1
//   # One line per frame: FRAME QW QX QY QZ TX TY TZ
//   0 0.99999 0.001 ...
//   1 0.99998 0.002 ...
//
// The first line is the magic "# benthic-synth poses" and the format version (1); other '#'
// lines and empty lines are comments. Frames are numbered from 0, one line each, in order.
// The pose is rig_from_world (X_rig = R(q) X_world + t, metres); the rig frame is the left
// camera, so the right camera's pose is right_from_left * rig_from_world (R, T of
// gt/true_calibration.yaml). Numbers carry 17 significant digits.
#include <string>
#include <vector>

#include "benthic/camera/rigid3d.h"

namespace benthic {

inline constexpr int kSynthPosesVersion = 1;

// Writes rig_from_world[i] as frame i to `path` atomically.
void WriteSynthPoses(const std::vector<Rigid3d>& rig_from_world, const std::string& path);

// rig_from_world per frame, frame i at index i, each quaternion normalised. BadInput naming
// the file (and line) for: a missing file, another first line, a newer version, a malformed
// line, and frames not numbered 0, 1, 2, ... in order.
std::vector<Rigid3d> ReadSynthPoses(const std::string& path);

}  // namespace benthic
