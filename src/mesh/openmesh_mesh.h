#pragma once
// A TriangleMesh in OpenMesh's half-edge structure and back, for the cleaning steps that need
// connectivity (clean.h). Points are double precision; each vertex remembers the TriangleMesh
// vertex it came from, so that its attributes follow it.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstddef>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct OpenMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

struct OpenMeshCopy {
  OmMesh mesh;
  OpenMesh::VPropHandleT<int> origin;  // the TriangleMesh vertex each vertex came from
  std::size_t refused = 0;  // faces OpenMesh refused: they would make an edge non-manifold
};

// Every vertex, and the faces in order (those that OpenMesh refuses are counted, not added;
// its complaints are kept off the log).
void ToOpenMesh(const TriangleMesh& mesh, OpenMeshCopy& copy);

// The live vertices and faces of `copy` (garbage collected), with the attributes of `source`'s
// vertices they came from; `source` is replaced.
void FromOpenMesh(OpenMeshCopy& copy, TriangleMesh& source);

}  // namespace benthic
