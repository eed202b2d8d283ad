// Faces that OpenMesh refuses, and the repair of needles and caps (clean.h, steps 2 and 3).
#include <algorithm>
#include <array>
#include <cmath>

#include "benthic/mesh/clean.h"
#include "openmesh_mesh.h"

namespace benthic {
namespace {

enum class Repair { kNone, kCollapsed, kFlipped, kRemoved };

// A needle's shortest edge collapsed (either way), a cap's longest edge flipped, else the face
// removed; kNone when the face is not thin.
Repair RepairFace(OmMesh& om, OmMesh::FaceHandle f, double ratio) {
  std::array<OmMesh::HalfedgeHandle, 3> h;
  std::array<double, 3> length;
  int k = 0;
  for (const OmMesh::HalfedgeHandle e : om.fh_range(f)) {
    h[k] = e;
    length[k++] = om.calc_edge_length(e);
  }
  const int longest = static_cast<int>(std::max_element(length.begin(), length.end()) - length.begin());
  const int shortest = static_cast<int>(std::min_element(length.begin(), length.end()) - length.begin());
  const double l = length[longest];
  const OmMesh::Point a = om.point(om.from_vertex_handle(h[0]));
  const OmMesh::Point b = om.point(om.to_vertex_handle(h[0]));
  const OmMesh::Point c = om.point(om.to_vertex_handle(om.next_halfedge_handle(h[0])));
  const double height = l > 0 ? ((b - a) % (c - a)).norm() / l : 0;
  if (!(length[shortest] < ratio * l) && !(height < ratio * l) && l > 0) return Repair::kNone;
  if (!(length[shortest] >= ratio * l) || l == 0) {  // a needle (or all three corners at one place)
    for (const OmMesh::HalfedgeHandle e : {h[shortest], om.opposite_halfedge_handle(h[shortest])}) {
      if (om.is_collapse_ok(e)) {
        om.collapse(e);
        return Repair::kCollapsed;
      }
    }
  } else {  // a cap: its longest edge, flipped, joins the apex to the neighbour's far corner
    const OmMesh::EdgeHandle e = om.edge_handle(h[longest]);
    if (!om.is_boundary(e) && om.is_flip_ok(e)) {
      om.flip(e);
      return Repair::kFlipped;
    }
  }
  om.delete_face(f, true);
  return Repair::kRemoved;
}

}  // namespace

ThinFaceStats RepairThinFaces(TriangleMesh& mesh, double needle_ratio) {
  OpenMeshCopy copy;
  ToOpenMesh(mesh, copy);
  ThinFaceStats stats;
  stats.refused = copy.refused;
  OmMesh& om = copy.mesh;
  // A flip can make a new thin face: a few passes, each over the faces thin at its start.
  for (int pass = 0; pass < 3 && needle_ratio > 0; ++pass) {
    std::size_t repaired = 0;
    for (const OmMesh::FaceHandle f : om.faces()) {  // skips the faces deleted meanwhile
      switch (RepairFace(om, f, needle_ratio)) {
        case Repair::kNone: continue;
        case Repair::kCollapsed: ++stats.collapsed; break;
        case Repair::kFlipped: ++stats.flipped; break;
        case Repair::kRemoved: ++stats.removed; break;
      }
      ++repaired;
    }
    if (repaired == 0) break;
  }
  FromOpenMesh(copy, mesh);
  return stats;
}

}  // namespace benthic
