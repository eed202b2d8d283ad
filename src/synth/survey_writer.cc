#include "survey_writer.h"

// OpenMesh's IO header must come before the mesh types.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"

namespace benthic {
namespace {

struct MeshTraits : OpenMesh::DefaultTraits {
  VertexAttributes(OpenMesh::Attributes::Color);
  using Color = OpenMesh::Vec3uc;
};
using PlyMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

}  // namespace

void WriteGroundTruthMesh(const TriangleMesh& mesh, const std::string& path) {
  PlyMesh out;
  std::vector<PlyMesh::VertexHandle> handles;
  handles.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const auto h = out.add_vertex(PlyMesh::Point(v.x(), v.y(), v.z()));
    const auto& a = mesh.albedo[i];
    const auto byte = [](float x) {
      return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
    };
    out.set_color(h, PlyMesh::Color(byte(a.x()), byte(a.y()), byte(a.z())));
    handles.push_back(h);
  }
  for (const auto& t : mesh.triangles) out.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
  const std::string temporary = TemporaryPathFor(path);
  const OpenMesh::IO::Options options =
      OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::LSB | OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::write_mesh(out, temporary, options)) {
    throw BadInput(path + ": cannot write the mesh");
  }
  CommitTemporary(temporary, path);
}

}  // namespace benthic
