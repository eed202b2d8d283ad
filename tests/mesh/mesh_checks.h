#pragma once
// Topology checks on triangle meshes shared by the mesh tests: how many faces use each edge,
// whether every directed edge has its reverse (no crack), the enclosed volume's sign.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace benthic::testing {

struct EdgeCounts {
  std::size_t edges = 0;        // distinct undirected edges
  std::size_t shared_by_two = 0;
  std::size_t boundary = 0;     // used by one face
  std::size_t more = 0;         // used by three or more
  std::size_t unmatched = 0;    // directed edges used more often than their reverse
  std::size_t degenerate = 0;   // faces with a repeated vertex
};

inline EdgeCounts CountEdges(const std::vector<Eigen::Vector3i>& faces) {
  std::map<std::pair<int, int>, int> directed;
  EdgeCounts c;
  for (const Eigen::Vector3i& f : faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) ++c.degenerate;
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  }
  std::map<std::pair<int, int>, int> undirected;
  for (const auto& [e, n] : directed) {
    undirected[{std::min(e.first, e.second), std::max(e.first, e.second)}] += n;
    const auto reverse = directed.find({e.second, e.first});
    if (n > (reverse == directed.end() ? 0 : reverse->second)) c.unmatched += n - (reverse == directed.end() ? 0 : reverse->second);
  }
  c.edges = undirected.size();
  for (const auto& [e, n] : undirected) {
    if (n == 1) ++c.boundary;
    else if (n == 2) ++c.shared_by_two;
    else ++c.more;
  }
  return c;
}

// Six times the signed volume enclosed (positive when the faces' normals point outward).
inline double SignedVolume6(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& faces) {
  double sum = 0;
  for (const Eigen::Vector3i& f : faces) sum += v[f[0]].dot(v[f[1]].cross(v[f[2]]));
  return sum;
}

// V - E + F over the vertices the faces use.
inline long EulerCharacteristic(const std::vector<Eigen::Vector3i>& faces) {
  std::set<int> vertices;
  std::set<std::pair<int, int>> edges;
  for (const Eigen::Vector3i& f : faces) {
    for (int k = 0; k < 3; ++k) {
      vertices.insert(f[k]);
      edges.insert({std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3])});
    }
  }
  return static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + static_cast<long>(faces.size());
}

}  // namespace benthic::testing
