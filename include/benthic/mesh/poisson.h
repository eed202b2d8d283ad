#pragma once
// Screened Poisson surface reconstruction (Kazhdan and Hoppe 2013) through Open3D's
// TriangleMesh::CreateFromPointCloudPoisson, which runs Kazhdan's own code; Open3D's headers stay
// in poisson.cc. The result is watertight (an open seabed comes back closed into a blob), so it
// is trimmed afterwards (trim.h) with the densities returned here.
//
// Open3D 0.16 does not expose Kazhdan's point weight (the screening term's strength): it is
// fixed at 2, Kazhdan's default (twice the B-spline degree).
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct PoissonOptions {
  int depth = 0;         // octree depth; 0: the depth whose finest cells match the samples' scale
  double scale = 1.1;    // the reconstruction cube's size over the samples' bounding cube
  bool linear_fit = false;  // place vertices by linear interpolation of the implicit function
};

struct PoissonSurface {
  TriangleMesh mesh;              // vertices and faces (no attributes)
  std::vector<double> densities;  // per vertex: Kazhdan's sample density estimate there
  int depth = 0;                  // the octree depth used
  double cell = 0;                // metres: the finest octree cells' size at that depth
};

// The depth whose finest cells are nearest the median sample scale (on a log scale: cells
// between 0.71 and 1.41 times it), over the cube `scale` times the cloud's largest extent
// (clamped to 5..14): about one sample per finest cell on the surface; then one level less at a
// time while Open3D's Poisson would need more than `memory_bytes` (PoissonBytes). `cloud` must
// have scales.
int AutomaticPoissonDepth(const PointCloud& cloud, double scale, double memory_bytes);

// What Open3D's Poisson needs for `points` samples of median scale `spacing` with finest cells of
// `cell` metres: about 2.5 KB per finest cell the surface crosses, points x (spacing / cell)^2
// (measured: 3.55 GB for 0.94 M points at 4 mm spacing with 2.9 mm cells, 4.49 GB for 3.78 M at
// 2 mm with 2.9 mm cells, over 13.9 GB at 2 mm with 1.45 mm cells: benchmarks/mesh/RESULTS.md).
double PoissonBytes(std::size_t points, double spacing, double cell);

// The finest cells' size at `depth`: the cube `scale` times the cloud's largest extent, over
// 2^depth.
double PoissonCellSize(const PointCloud& cloud, double scale, int depth);

// `cloud` must have normals (InternalError otherwise: ReadMeshInput checks them) and, when
// options.depth is 0, scales. `threads` 0: all cores.
PoissonSurface ReconstructPoisson(const PointCloud& cloud, const PoissonOptions& options,
                                  int threads, ProgressSink& progress = NoProgress());

}  // namespace benthic
