// benthic-mesh's call of FSSR (fssr_method.h).
#include "fssr_method.h"

namespace benthic {

bool FssrAvailable() { return true; }

TriangleMesh MeshWithFssr(const PointCloud& cloud, const FssrOptions& options,
                          ProgressSink& progress, FssrStats& stats) {
  return ReconstructFssr(cloud, options, progress, &stats);
}

}  // namespace benthic
