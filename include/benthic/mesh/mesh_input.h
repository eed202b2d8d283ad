#pragma once
// The input of benthic-mesh: a PLY point cloud (geometry/point_cloud.h), checked for what a
// mesher needs before anything is written.
#include <string>

#include "benthic/geometry/point_cloud.h"

namespace benthic {

// Reads the cloud at `path`. BadInput naming the file when it is missing (with `missing_hint`,
// what to run to make it), not a PLY file, a mesh (a face element with faces: give the cloud
// instead), has no points, a non-finite coordinate, a scale that is not a positive number, no
// normals or a normal that is zero or not finite (the message says how to get them: both
// methods need oriented points). The normals come back of unit length.
PointCloud ReadMeshInput(const std::string& path, const std::string& missing_hint = "");

}  // namespace benthic
