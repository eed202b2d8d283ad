#pragma once
// Normals of a depth map from its own depths: at each pixel, the normal of the plane fitted (least
// squares) to the 3D points of the (2 radius + 1)^2 window around it that lie on the same surface
// (depth within 5 % of the pixel's), turned to face the camera. Pixels without a depth, or with
// fewer than 6 such points, get NaN.
#include "benthic/camera/camera.h"
#include "benthic/image/depth_map.h"

namespace benthic {

// Sets map.normals; `camera` is the map's PINHOLE camera.
void ComputeNormals(const Camera& camera, DepthMap& map, int radius = 3);

}  // namespace benthic
