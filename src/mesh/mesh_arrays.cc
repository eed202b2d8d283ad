// Reindexing a mesh's vertices with their attributes (mesh_arrays.h).
#include "mesh_arrays.h"

namespace benthic {
namespace {

template <typename T>
void Gather(std::vector<T>& column, const std::vector<int>& origin, bool present) {
  if (!present) {
    column.clear();
    return;
  }
  std::vector<T> out;
  out.reserve(origin.size());
  for (const int i : origin) out.push_back(column[i]);
  column = std::move(out);
}

}  // namespace

void GatherVertices(TriangleMesh& mesh, const std::vector<int>& origin) {
  const bool normals = mesh.HasNormals(), colours = mesh.HasColour(),
             confidences = mesh.HasConfidences();
  Gather(mesh.normals, origin, normals);
  Gather(mesh.colours, origin, colours);
  Gather(mesh.confidences, origin, confidences);
  Gather(mesh.vertices, origin, true);
}

void DropUnusedVertices(TriangleMesh& mesh) {
  std::vector<int> renumber(mesh.vertices.size(), -1), origin;
  for (const Eigen::Vector3i& face : mesh.faces) {
    for (int k = 0; k < 3; ++k) renumber[face[k]] = 0;
  }
  for (std::size_t v = 0; v < renumber.size(); ++v) {  // in their order
    if (renumber[v] < 0) continue;
    renumber[v] = static_cast<int>(origin.size());
    origin.push_back(static_cast<int>(v));
  }
  if (origin.size() == mesh.vertices.size()) return;
  for (Eigen::Vector3i& face : mesh.faces) {
    for (int k = 0; k < 3; ++k) face[k] = renumber[face[k]];
  }
  GatherVertices(mesh, origin);
}

}  // namespace benthic
