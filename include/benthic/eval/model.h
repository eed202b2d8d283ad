#pragma once
// A model or ground truth as benthic-eval sees it: a triangle mesh (a point cloud has no
// faces; geometry/triangle_mesh.h) and the file it was read from, for messages. Read from PLY
// (geometry/triangle_mesh.h), OBJ (geometry/obj.h) or a COLMAP text sparse model's
// points3D.txt (`ID X Y Z R G B ERROR TRACK...` per line, `#` comments).
#include <Eigen/Geometry>
#include <string>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct Model : TriangleMesh {
  std::string path;  // where it was read from (for messages)
};

// Reads by content and name: "ply" magic, ".obj", "points3D.txt". Throws BadInput naming the
// file for anything else, a malformed file, no vertices, a non-finite coordinate or a face
// index out of range.
Model ReadModel(const std::string& path);

Model ReadColmapPoints(const std::string& path);

// Throws BadInput naming the file when `model` is not a mesh, or when its triangles do not form
// a manifold, consistently oriented surface (CGAL's is_polygon_soup_a_polygon_mesh): what a
// ground truth must be.
void CheckManifoldMesh(const Model& model);

}  // namespace benthic
