// Quadric decimation to a face budget through OpenMesh's Decimater (clean.h, step 6).
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "benthic/core/error.h"
#include "benthic/mesh/clean.h"
#include "openmesh_mesh.h"

namespace benthic {
namespace {

// One decimation to at most `faces` (fewer when the locked vertices allow no more); returns
// the faces left.
std::size_t Decimate(OmMesh& om, std::size_t faces) {
  om.update_face_normals();
  OpenMesh::Decimater::DecimaterT<OmMesh> decimater(om);
  OpenMesh::Decimater::ModQuadricT<OmMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OmMesh>::Handle flipping;
  decimater.add(quadric);
  decimater.add(flipping);
  decimater.module(quadric).unset_max_err();
  decimater.initialize();
  decimater.decimate_to_faces(0, faces);
  om.garbage_collection();
  return om.n_faces();
}

}  // namespace

void DecimateToFaces(TriangleMesh& mesh, int faces) {
  if (faces <= 0 || mesh.faces.size() <= static_cast<std::size_t>(faces)) return;
  OpenMeshCopy copy;
  ToOpenMesh(mesh, copy);
  Ensure(copy.refused == 0, "decimation: the mesh is not manifold (clean it first)");
  OmMesh& om = copy.mesh;
  const auto budget = static_cast<std::size_t>(faces);
  // The boundary stays where it is (quadrics alone would pull it in, shrinking the coverage)
  // unless the budget cannot be met otherwise.
  for (const OmMesh::VertexHandle v : om.vertices()) om.status(v).set_locked(om.is_boundary(v));
  if (Decimate(om, budget) > budget) {
    for (const OmMesh::VertexHandle v : om.vertices()) om.status(v).set_locked(false);
    Decimate(om, budget);
  }
  FromOpenMesh(copy, mesh);
}

}  // namespace benthic
