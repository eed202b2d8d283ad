#include "benthic/texture/patches.h"

#include <algorithm>
#include <unordered_map>

namespace benthic {

Patches BuildPatches(const TriangleMesh& mesh, const FaceGraph& graph, const std::vector<int>& labels) {
  Patches out;
  const int faces = static_cast<int>(mesh.faces.size());
  out.face_patch.assign(faces, -1);
  std::vector<int> stack;
  for (int start = 0; start < faces; ++start) {
    if (labels[start] < 0 || out.face_patch[start] >= 0) continue;
    const int id = static_cast<int>(out.patches.size());
    Patch patch;
    patch.view = labels[start];
    out.face_patch[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      patch.faces.push_back(f);
      for (int e : graph.face_edges[f]) {
        const int g = graph.Other(e, f);
        if (labels[g] == patch.view && out.face_patch[g] < 0) {
          out.face_patch[g] = id;
          stack.push_back(g);
        }
      }
    }
    std::sort(patch.faces.begin(), patch.faces.end());
    out.patches.push_back(std::move(patch));
  }
  out.corners.assign(3 * static_cast<std::size_t>(faces), -1);
  for (std::size_t p = 0; p < out.patches.size(); ++p) {
    std::unordered_map<int, int> index;  // mesh vertex -> patch vertex
    for (int f : out.patches[p].faces) {
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.faces[f][k];
        auto [it, added] = index.emplace(v, static_cast<int>(out.vertices.size()));
        if (added) out.vertices.push_back({static_cast<int>(p), v});
        out.corners[3 * static_cast<std::size_t>(f) + k] = it->second;
      }
    }
  }
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const int a = out.face_patch[graph.edges[e].a], b = out.face_patch[graph.edges[e].b];
    if (a != b) out.seam_edges.push_back(static_cast<int>(e));
  }
  return out;
}

}  // namespace benthic
