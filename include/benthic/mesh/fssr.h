#pragma once
// Floating-scale surface reconstruction (Fuhrmann and Goesele 2014), benthic's own
// implementation: an oriented point cloud with a per-sample scale in, an open triangle mesh with
// a confidence per vertex out. docs/mesh.md describes the algorithm.
//
// Each sample is inserted into an octree at the level whose node size matches its scale; every
// sample's compactly supported basis function (a derivative-of-Gaussian along its normal,
// Gaussian across it, weighted by its scale) is summed into an implicit function and a
// confidence at the corners of the octree's leaves (where no sample reaches, the sign is the
// nearest sample's side, or spreads from corners that have one); the zero set is extracted on
// the octree without cracks between leaves of different sizes (octree_isosurface.h) and its
// vertices moved onto the function's zero set; faces whose confidence is low are removed.
#include <cstddef>

#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct FssrOptions {
  double scale_factor = 1.0;   // multiplies every sample's scale before insertion
  double min_confidence = 1.0; // faces with a vertex below this (summed weight) are removed
  int refine_steps = 4;        // evaluations of the function per vertex to move it onto the
                               // zero set along its octree edge (0: linear interpolation only)
  int threads = 0;             // 0: all cores (else a oneTBB arena of this many threads)

  // BadInput naming the option when a value is out of range (scale_factor > 0, min_confidence
  // >= 0, 0 <= refine_steps <= 10, threads >= 0, all finite).
  void Check() const;
};

struct FssrStats {
  std::size_t samples = 0;      // samples inserted
  std::size_t skipped = 0;      // points left out: no usable normal, scale or confidence
  std::size_t clamped = 0;      // samples finer than the deepest level, inserted there
  int finest_level = 0;         // the octree's depth (0 = the root)
  double finest_node = 0;       // the side of a node at that level, metres
  std::size_t octree_nodes = 0;
  std::size_t leaves = 0;
  std::size_t leaf_corners = 0; // corners the implicit function was evaluated at
  std::size_t unreached_corners = 0;  // corners no sample reaches (their sign spread to them)
  std::size_t faces_before_confidence = 0;
  std::size_t vertices = 0;     // in the mesh returned
  std::size_t faces = 0;
  // Wall time of each step, seconds: samples and octree, the function at the corners, the
  // surface on the octree, the vertices onto the zero set, the mesh (confidence removal).
  double octree_s = 0, corners_s = 0, surface_s = 0, vertices_s = 0, mesh_s = 0;
};

// `cloud` must have normals and scales (BadInput otherwise, naming what is missing); its
// confidences, when it has them, weight the samples. The mesh has per-vertex normals (the
// implicit function's gradient, pointing to the front of the samples), colours when the cloud
// has them (weighted like the function) and confidences (the summed weight at the vertex; with
// refine_steps 0 the smaller of its octree edge's corners'). The same for any number of threads.
TriangleMesh ReconstructFssr(const PointCloud& cloud, const FssrOptions& options,
                             ProgressSink& progress = NoProgress(), FssrStats* stats = nullptr);

}  // namespace benthic
