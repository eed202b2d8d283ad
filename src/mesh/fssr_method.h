#pragma once
// benthic-mesh's call of FSSR (fssr.h), in a file of its own: fssr_method.cc calls
// ReconstructFssr; fssr_method_unavailable.cc stands in for it in a build without FSSR.
#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mesh/fssr.h"

namespace benthic {

// False in a build without FSSR (then MeshWithFssr throws InternalError).
bool FssrAvailable();

// The FSSR surface of `cloud` (normals and scales), with FSSR's confidences per vertex.
TriangleMesh MeshWithFssr(const PointCloud& cloud, const FssrOptions& options,
                          ProgressSink& progress, FssrStats& stats);

}  // namespace benthic
