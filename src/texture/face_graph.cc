#include "benthic/texture/face_graph.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Geometry>

namespace benthic {

FaceGraph BuildFaceGraph(const TriangleMesh& mesh) {
  FaceGraph graph;
  const int faces = static_cast<int>(mesh.faces.size());
  graph.face_edges.resize(faces);
  // Each mesh edge (its two vertices, smaller first) with the faces around it.
  std::unordered_map<std::uint64_t, std::vector<int>> around;
  around.reserve(3 * mesh.faces.size() / 2 + 1);
  for (int f = 0; f < faces; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = static_cast<std::uint32_t>(mesh.faces[f][k]);
      const std::uint32_t v = static_cast<std::uint32_t>(mesh.faces[f][(k + 1) % 3]);
      if (u == v) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
      around[key].push_back(f);
    }
  }
  std::vector<std::pair<std::uint64_t, std::vector<int>>> sorted(around.begin(), around.end());
  std::sort(sorted.begin(), sorted.end());  // the same graph whatever the hash order
  for (auto& [key, list] : sorted) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const int e = static_cast<int>(graph.edges.size());
        graph.edges.push_back({list[i], list[j],
                               {static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)}});
        graph.face_edges[list[i]].push_back(e);
        graph.face_edges[list[j]].push_back(e);
      }
    }
  }
  return graph;
}

FaceGeometry FaceGeometryOf(const TriangleMesh& mesh) {
  FaceGeometry g;
  const std::size_t n = mesh.faces.size();
  g.centroids.resize(n);
  g.normals.resize(n);
  g.areas.resize(n);
  for (std::size_t f = 0; f < n; ++f) {
    const Eigen::Vector3d& a = mesh.vertices[mesh.faces[f][0]];
    const Eigen::Vector3d& b = mesh.vertices[mesh.faces[f][1]];
    const Eigen::Vector3d& c = mesh.vertices[mesh.faces[f][2]];
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double norm = cross.norm();
    g.centroids[f] = (a + b + c) / 3.0;
    g.areas[f] = 0.5 * norm;
    g.normals[f] = norm > 0 ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::Zero();
  }
  return g;
}

}  // namespace benthic
