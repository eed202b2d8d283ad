#pragma once
// benthic-mesh's call of FSSR (fssr.h): ReconstructFssr with its figures logged.
#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mesh/fssr.h"

namespace benthic {

// The FSSR surface of `cloud` (normals and scales), with FSSR's confidences per vertex.
TriangleMesh MeshWithFssr(const PointCloud& cloud, const FssrOptions& options,
                          ProgressSink& progress, FssrStats& stats);

}  // namespace benthic
