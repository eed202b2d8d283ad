#pragma once
// A model or ground truth as benthic-eval sees it: vertices (metres), optional per-vertex
// colours and triangles (none for a point cloud), read from PLY (ascii or binary, any byte
// order), OBJ or a COLMAP text sparse model (points3D.txt).
//
// PLY: the element `vertex` with float or double `x y z` and optional `red green blue`
// (uchar 0..255 or float 0..1); the element `face` with a list `vertex_indices` (or
// `vertex_index`); other elements and properties are skipped. Polygons are split into fans of
// triangles. OBJ: `v x y z [r g b]` and `f a b c ...` (1-based or negative indices, with
// optional /vt/vn parts); everything else is ignored. points3D.txt: `ID X Y Z R G B ERROR
// TRACK...` per line, `#` comments.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace benthic {

struct Model {
  std::string path;                       // where it was read from (for messages)
  std::vector<Eigen::Vector3d> vertices;  // metres
  std::vector<Eigen::Vector3f> colours;   // per vertex, linear 0..1; empty when none
  std::vector<Eigen::Vector3i> faces;     // triangles, indices into vertices; empty: a cloud

  bool IsMesh() const { return !faces.empty(); }
  bool HasColour() const { return !colours.empty() && colours.size() == vertices.size(); }
};

// Reads by content and name: "ply" magic, ".obj", "points3D.txt". Throws BadInput naming the
// file for anything else, a malformed file, no vertices, a non-finite coordinate or a face
// index out of range.
Model ReadModel(const std::string& path);

Model ReadPly(const std::string& path);
Model ReadObj(const std::string& path);
Model ReadColmapPoints(const std::string& path);

// Throws BadInput naming the file when `model` is not a mesh, or when its triangles do not form
// a manifold, consistently oriented surface (CGAL's is_polygon_soup_a_polygon_mesh): what a
// ground truth must be.
void CheckManifoldMesh(const Model& model);

// Binary little-endian PLY: float x y z, uchar red green blue when `model` has colours, faces
// as uchar-counted int lists. `extra_comment` lines go into the header. Atomic.
void WritePly(const std::string& path, const Model& model,
              const std::vector<std::string>& comments = {});

}  // namespace benthic
