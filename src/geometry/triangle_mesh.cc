// Triangle meshes: the checks and the PLY file (triangle_mesh.h).
#include "benthic/geometry/triangle_mesh.h"

#include <limits>

#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"
#include "vertex_columns.h"

namespace benthic {
namespace {

using namespace ply_detail;

const PlyProperty* FaceList(const PlyElement& face, const std::string& path) {
  const PlyProperty* list = face.Find("vertex_indices");
  if (list == nullptr) list = face.Find("vertex_index");
  if (list == nullptr || !list->IsList()) {
    throw BadInput(path + ": the PLY faces have no vertex_indices list");
  }
  return list;
}

// The faces as fans of triangles, with their texture coordinates when the file has them.
void ReadFaces(const PlyElement& face, const std::string& path, TriangleMesh& mesh) {
  const PlyProperty& list = *FaceList(face, path);
  const PlyProperty* texcoord = face.Find("texcoord");
  if (texcoord != nullptr && !texcoord->IsList()) texcoord = nullptr;
  mesh.faces.reserve(face.count);
  std::size_t first = 0, first_uv = 0;
  for (std::size_t i = 0; i < face.count; ++i) {
    const std::uint32_t n = list.list_sizes[i];
    if (n < 3) throw BadInput(path + ": face " + std::to_string(i) + " has fewer than 3 vertices");
    const bool uv = texcoord != nullptr && texcoord->list_sizes[i] == 2 * n;
    // An index that is no int is -1: CheckTriangleMesh refuses it with the others out of range.
    const auto corner = [&](std::uint32_t j) {
      const double v = list.values[first + j];
      return v >= 0 && v <= std::numeric_limits<int>::max() ? static_cast<int>(v) : -1;
    };
    const auto uv_of = [&](std::uint32_t j) {
      return Eigen::Vector2f(texcoord->values[first_uv + 2 * j], texcoord->values[first_uv + 2 * j + 1]);
    };
    for (std::uint32_t j = 1; j + 1 < n; ++j) {
      mesh.faces.emplace_back(corner(0), corner(j), corner(j + 1));
      if (!uv) continue;
      for (const std::uint32_t k : {0u, j, j + 1}) mesh.uvs.push_back(uv_of(k));
    }
    first += n;
    if (texcoord != nullptr) first_uv += texcoord->list_sizes[i];
  }
  if (!mesh.HasUvs()) mesh.uvs.clear();  // only when every face has its coordinates
}

}  // namespace

void CheckTriangleMesh(const TriangleMesh& mesh, const std::string& path) {
  CheckFinite(mesh.vertices, path);
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const Eigen::Vector3i& f = mesh.faces[i];
    if (f.minCoeff() < 0 || f.maxCoeff() >= n) {
      throw BadInput(path + ": triangle " + std::to_string(i) +
                     " refers to a vertex that does not exist (the file has " +
                     std::to_string(n) + " vertices)");
    }
  }
}

TriangleMesh ReadMeshPly(const std::string& path) {
  const PlyData ply = ReadPly(path);
  TriangleMesh mesh;
  if (const PlyElement* vertex = ply.Find("vertex")) {
    mesh.vertices = Positions(*vertex, path);
    for (const Eigen::Vector3d& n : Vector3Columns(*vertex, "nx", "ny", "nz", path)) {
      mesh.normals.push_back(n.cast<float>());
    }
    mesh.colours = ColourColumns(*vertex, path);
    mesh.confidences = FloatColumn(*vertex, "confidence", path);
  }
  if (const PlyElement* face = ply.Find("face")) ReadFaces(*face, path, mesh);
  CheckTriangleMesh(mesh, path);
  return mesh;
}

void WriteMeshPly(const std::string& path, const TriangleMesh& mesh,
                  const std::vector<std::string>& comments) {
  PlyData ply;
  ply.comments = comments;
  PlyElement& vertex = ply.elements.emplace_back();
  vertex.name = "vertex";
  vertex.count = mesh.vertices.size();
  AddVector3(vertex, "x", "y", "z", PlyType::kFloat32, mesh.vertices);
  if (mesh.HasNormals()) AddVector3(vertex, "nx", "ny", "nz", PlyType::kFloat32, mesh.normals);
  if (mesh.HasColour()) AddColours(vertex, mesh.colours);
  if (mesh.HasConfidences()) AddFloatColumn(vertex, "confidence", mesh.confidences);
  PlyElement& face = ply.elements.emplace_back();
  face.name = "face";
  face.count = mesh.faces.size();
  std::vector<double> corners;
  corners.reserve(3 * mesh.faces.size());
  for (const Eigen::Vector3i& f : mesh.faces) corners.insert(corners.end(), {double(f[0]), double(f[1]), double(f[2])});
  face.AddList("vertex_indices", PlyType::kUint8, PlyType::kInt32,
               std::vector<std::uint32_t>(face.count, 3), std::move(corners));
  if (mesh.HasUvs()) {
    std::vector<double> uv;
    uv.reserve(2 * mesh.uvs.size());
    for (const Eigen::Vector2f& t : mesh.uvs) uv.insert(uv.end(), {double(t.x()), double(t.y())});
    face.AddList("texcoord", PlyType::kUint8, PlyType::kFloat32,
                 std::vector<std::uint32_t>(face.count, 6), std::move(uv));
  }
  WritePly(path, ply);
}

}  // namespace benthic
