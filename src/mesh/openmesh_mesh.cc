// A TriangleMesh in OpenMesh and back (openmesh_mesh.h).
#include "openmesh_mesh.h"

#include <OpenMesh/Core/System/omstream.hh>

#include "mesh_arrays.h"

namespace benthic {

void ToOpenMesh(const TriangleMesh& mesh, OpenMeshCopy& copy) {
  OmMesh& om = copy.mesh;
  om.add_property(copy.origin);
  om.reserve(mesh.vertices.size(), 3 * mesh.faces.size() / 2, mesh.faces.size());
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    handles.push_back(om.add_vertex(OmMesh::Point(p.x(), p.y(), p.z())));
    om.property(copy.origin, handles.back()) = static_cast<int>(i);
  }
  const bool was_enabled = omerr().is_enabled();
  omerr().disable();  // OpenMesh reports each refused face on stderr
  for (const Eigen::Vector3i& f : mesh.faces) {
    if (!om.add_face(handles[f[0]], handles[f[1]], handles[f[2]]).is_valid()) ++copy.refused;
  }
  if (was_enabled) omerr().enable();
}

void FromOpenMesh(OpenMeshCopy& copy, TriangleMesh& source) {
  OmMesh& om = copy.mesh;
  om.garbage_collection();
  std::vector<int> origin;
  origin.reserve(om.n_vertices());
  std::vector<Eigen::Vector3d> points;
  points.reserve(om.n_vertices());
  for (const OmMesh::VertexHandle v : om.vertices()) {
    origin.push_back(om.property(copy.origin, v));
    const OmMesh::Point& p = om.point(v);
    points.emplace_back(p[0], p[1], p[2]);
  }
  source.faces.clear();
  source.faces.reserve(om.n_faces());
  for (const OmMesh::FaceHandle f : om.faces()) {
    Eigen::Vector3i face;
    int k = 0;
    for (const OmMesh::VertexHandle v : om.fv_range(f)) face[k++] = v.idx();
    source.faces.push_back(face);
  }
  GatherVertices(source, origin);
  source.vertices = std::move(points);  // moved by collapses
  DropUnusedVertices(source);
}

}  // namespace benthic
