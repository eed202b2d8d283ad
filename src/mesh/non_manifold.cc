// Splitting non-manifold vertices, one copy per fan of faces (clean.h, step 4).
#include <algorithm>
#include <numeric>

#include "benthic/mesh/clean.h"
#include "mesh_arrays.h"

namespace benthic {
namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The faces around each vertex: faces_of[offset[v] .. offset[v + 1]).
void FacesAroundVertices(const TriangleMesh& mesh, std::vector<int>& offset,
                         std::vector<int>& faces_of) {
  offset.assign(mesh.vertices.size() + 1, 0);
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) ++offset[f[k] + 1];
  }
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  faces_of.resize(offset.back());
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    for (int k = 0; k < 3; ++k) faces_of[fill[mesh.faces[i][k]]++] = static_cast<int>(i);
  }
}

}  // namespace

std::size_t SplitNonManifoldVertices(TriangleMesh& mesh) {
  std::vector<int> offset, faces_of;
  FacesAroundVertices(mesh, offset, faces_of);
  std::vector<int> origin(mesh.vertices.size());
  std::iota(origin.begin(), origin.end(), 0);
  std::size_t split = 0;
  std::vector<int> parent, other, first_with;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const int begin = offset[v], count = offset[v + 1] - begin;
    if (count < 2) continue;
    // Faces around v sharing an edge from v (another corner in common) are one fan.
    parent.resize(count);
    std::iota(parent.begin(), parent.end(), 0);
    other.clear();
    first_with.clear();
    for (int j = 0; j < count; ++j) {
      const Eigen::Vector3i& f = mesh.faces[faces_of[begin + j]];
      for (int k = 0; k < 3; ++k) {
        if (f[k] == static_cast<int>(v)) continue;
        const auto seen = std::find(other.begin(), other.end(), f[k]);
        if (seen == other.end()) {
          other.push_back(f[k]);
          first_with.push_back(j);
        } else {
          parent[Find(parent, j)] = Find(parent, first_with[seen - other.begin()]);
        }
      }
    }
    // Every fan but the one of the first face gets its own copy of v.
    std::vector<std::pair<int, int>> copies;  // fan root, new vertex
    const int keep = Find(parent, 0);
    for (int j = 0; j < count; ++j) {
      const int root = Find(parent, j);
      if (root == keep) continue;
      auto it = std::find_if(copies.begin(), copies.end(), [&](auto& c) { return c.first == root; });
      if (it == copies.end()) {
        copies.emplace_back(root, static_cast<int>(origin.size()));
        origin.push_back(static_cast<int>(v));
        it = copies.end() - 1;
      }
      Eigen::Vector3i& f = mesh.faces[faces_of[begin + j]];
      for (int k = 0; k < 3; ++k) {
        if (f[k] == static_cast<int>(v)) f[k] = it->second;
      }
    }
    split += !copies.empty();
  }
  if (split > 0) GatherVertices(mesh, origin);
  return split;
}

}  // namespace benthic
