// Removing small connected components (clean.h, step 5).
#include <numeric>

#include "benthic/mesh/clean.h"
#include "mesh_arrays.h"

namespace benthic {
namespace {

int Root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::pair<std::size_t, std::size_t> RemoveSmallComponents(TriangleMesh& mesh, int min_faces) {
  // Faces are connected through their vertices: after SplitNonManifoldVertices, through edges.
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const Eigen::Vector3i& f : mesh.faces) {
    parent[Root(parent, f[1])] = Root(parent, f[0]);
    parent[Root(parent, f[2])] = Root(parent, f[0]);
  }
  std::vector<int> faces_in(mesh.vertices.size(), 0);
  for (const Eigen::Vector3i& f : mesh.faces) ++faces_in[Root(parent, f[0])];
  std::size_t components = 0;
  for (std::size_t v = 0; v < parent.size(); ++v) {
    components += Root(parent, static_cast<int>(v)) == static_cast<int>(v) && faces_in[v] > 0 &&
                  faces_in[v] < min_faces;
  }
  const std::size_t before = mesh.faces.size();
  std::erase_if(mesh.faces, [&](const Eigen::Vector3i& f) { return faces_in[Root(parent, f[0])] < min_faces; });
  DropUnusedVertices(mesh);
  return {components, before - mesh.faces.size()};
}

}  // namespace benthic
