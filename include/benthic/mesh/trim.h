#pragma once
// Trimming screened Poisson's closed surface to where there were samples: a vertex goes when
//   - its density (Kazhdan's estimate, poisson.h; it grows by about 1 when the samples are 4
//     times as dense, like an octree depth) is more than `density` below the median vertex's, or
//   - its nearest sample is farther than `distance` times that sample's scale, or than
//     `distance` times `min_scale` (Poisson's finest cell: a surface on coarser cells than the
//     samples cannot follow them closer than that) when that is larger;
// and a face goes with any of its vertices. The far side of the blob, and the membrane Poisson
// spans over a hole, are far from every sample; the fringes at the edge of the samples have a
// low density.
#include <cstddef>
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mesh/sample_index.h"

namespace benthic {

struct TrimOptions {
  double density = 1.5;   // below the median density by more than this: removed; 0: no check
  double distance = 2;    // farther from the nearest sample than this times its scale: removed;
                          // 0: no check
};

struct TrimStats {
  std::size_t low_density = 0;  // vertices removed by density
  std::size_t far = 0;          // vertices removed by distance (and not by density)
  std::size_t faces_removed = 0;
};

// `densities` has one value per vertex of `mesh`; `index` is built on `cloud`'s positions, and
// the cloud has scales. Vertices no face uses any more are dropped.
TrimStats TrimToSamples(TriangleMesh& mesh, const std::vector<double>& densities,
                        const PointCloud& cloud, const SampleIndex& index,
                        const TrimOptions& options, double min_scale = 0,
                        ProgressSink& progress = NoProgress());

}  // namespace benthic
