#pragma once
// Writing the ground truth of a synthetic survey (docs/synth-format.md).
#include <string>
#include <vector>

#include "benthic/camera/rigid3d.h"
#include "benthic/synth/scene.h"

namespace benthic {

// Binary little-endian PLY through OpenMesh: float x y z (metres), uchar red green blue (linear
// albedo x 255).
void WriteGroundTruthMesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace benthic
