#pragma once
// The faces of a mesh as a graph: two faces are neighbours when they share an edge (both of its
// vertices). The graph of the view-selection MRF and of the patches; with the faces' normals,
// centroids and areas the texturing steps use.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct FaceGraph {
  struct Edge {
    int a = -1, b = -1;               // the two faces, a < b
    std::array<int, 2> vertices{};    // the mesh edge they share
  };
  std::vector<Edge> edges;
  std::vector<std::vector<int>> face_edges;  // per face: indices into edges

  int Other(int edge, int face) const { return edges[edge].a == face ? edges[edge].b : edges[edge].a; }
};

// An edge shared by more than two faces links every pair of them.
FaceGraph BuildFaceGraph(const TriangleMesh& mesh);

struct FaceGeometry {
  std::vector<Eigen::Vector3d> centroids;
  std::vector<Eigen::Vector3d> normals;  // unit, by the corners' order (counter-clockwise); 0 when degenerate
  std::vector<double> areas;             // square metres
};
FaceGeometry FaceGeometryOf(const TriangleMesh& mesh);

}  // namespace benthic
