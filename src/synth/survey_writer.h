#pragma once
// Writing the ground truth of a synthetic survey (docs/synth-format.md).
#include <string>
#include <vector>

#include "benthic/camera/rigid3d.h"
#include "benthic/synth/scene.h"

namespace benthic {

// "# benthic-synth poses 1" and one line per frame: FRAME QW QX QY QZ TX TY TZ (rig_from_world).
void WritePoses(const std::vector<Rigid3d>& rig_from_world, const std::string& path);
std::vector<Rigid3d> ReadPoses(const std::string& path);

}  // namespace benthic
