#pragma once
// Floating-scale surface reconstruction (Fuhrmann and Goesele 2014), benthic's own
// implementation: an oriented point cloud with a per-sample scale in, an open triangle mesh with
// a confidence per vertex out. docs/mesh.md describes the algorithm.
//
// Each sample is inserted into an octree at the level whose node size matches its scale; every
// sample's compactly supported basis function (a derivative-of-Gaussian along its normal,
// Gaussian across it, weighted by its scale) is summed into an implicit function and a
// confidence at the corners of the octree's leaves; the zero set is extracted on the octree
// without cracks between leaves of different sizes; faces whose confidence is low are removed.
#include <cstddef>

#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct FssrOptions {
  double scale_factor = 1.0;   // multiplies every sample's scale before insertion
  double min_confidence = 1.0; // faces with a vertex below this (summed weight) are removed
  int threads = 0;             // 0: all cores
};

struct FssrStats {
  std::size_t samples = 0;      // samples inserted
  std::size_t octree_nodes = 0;
  std::size_t leaf_corners = 0; // corners the implicit function was evaluated at
  std::size_t faces_before_confidence = 0;
};

// `cloud` must have normals and scales (BadInput otherwise, naming what is missing). The mesh
// has per-vertex normals (from the implicit function's gradient), colours when the cloud has
// them (interpolated the same way as the function) and confidences.
TriangleMesh ReconstructFssr(const PointCloud& cloud, const FssrOptions& options,
                             ProgressSink& progress = NoProgress(), FssrStats* stats = nullptr);

}  // namespace benthic
