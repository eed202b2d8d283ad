// Cleaning a reconstructed mesh: the steps of clean.h in order.
#include "benthic/mesh/clean.h"

namespace benthic {

std::size_t DropRepeatedVertexFaces(TriangleMesh& mesh) {
  const std::size_t before = mesh.faces.size();
  std::erase_if(mesh.faces, [](const Eigen::Vector3i& f) {
    return f[0] == f[1] || f[1] == f[2] || f[0] == f[2];
  });
  return before - mesh.faces.size();
}

CleanStats CleanMesh(TriangleMesh& mesh, const CleanOptions& options, ProgressSink& progress) {
  CleanStats stats;
  Progress step(progress, "mesh", "clean", options.faces > 0 ? 4 : 3);
  stats.repeated_vertex_faces = DropRepeatedVertexFaces(mesh);
  const ThinFaceStats thin = RepairThinFaces(mesh, options.needle_ratio);
  stats.non_manifold_faces = thin.refused;
  stats.needles_collapsed = thin.collapsed;
  stats.caps_flipped = thin.flipped;
  stats.thin_faces_removed = thin.removed;
  step.Advance();
  stats.vertices_split = SplitNonManifoldVertices(mesh);
  step.Advance();
  std::tie(stats.components_removed, stats.component_faces_removed) =
      RemoveSmallComponents(mesh, options.min_component_faces);
  step.Advance();
  if (options.faces > 0 && mesh.faces.size() > static_cast<std::size_t>(options.faces)) {
    stats.faces_before_decimation = mesh.faces.size();
    DecimateToFaces(mesh, options.faces);
    stats.vertices_split += SplitNonManifoldVertices(mesh);  // none expected: collapses keep manifolds
    step.Advance();
  }
  return stats;
}

}  // namespace benthic
