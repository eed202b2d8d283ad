#pragma once
// Normals of a depth map from its own depths: the cross product of the 3D differences to the
// neighbouring pixels (central where both neighbours have a depth, else one-sided), turned to
// face the camera. Pixels without a depth, or whose neighbours have none on an axis, get NaN.
#include "benthic/camera/camera.h"
#include "benthic/image/depth_map.h"

namespace benthic {

// Sets map.normals; `camera` is the map's PINHOLE camera.
void ComputeNormals(const Camera& camera, DepthMap& map);

}  // namespace benthic
