// benthic-mesh's call of FSSR (fssr_method.h).
#include "fssr_method.h"

#include "benthic/core/logging.h"

namespace benthic {

TriangleMesh MeshWithFssr(const PointCloud& cloud, const FssrOptions& options,
                          ProgressSink& progress, FssrStats& stats) {
  TriangleMesh mesh = ReconstructFssr(cloud, options, progress, &stats);
  spdlog::info("mesh: fssr: {} samples ({} left out, {} finer than the deepest level) in an "
               "octree of depth {} (finest node {:.4g} m, {} leaves); {} of {} faces kept above "
               "confidence {}", stats.samples, stats.skipped, stats.clamped, stats.finest_level,
               stats.finest_node, stats.leaves, stats.faces, stats.faces_before_confidence,
               options.min_confidence);
  spdlog::debug("mesh: fssr: octree {:.2f} s, corners {:.2f} s, surface {:.2f} s, vertices "
                "{:.2f} s, mesh {:.2f} s", stats.octree_s, stats.corners_s, stats.surface_s,
                stats.vertices_s, stats.mesh_s);
  return mesh;
}

}  // namespace benthic
