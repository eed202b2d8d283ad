// Stands in for fssr_method.cc in a build without FSSR (fssr_method.h).
#include "benthic/core/error.h"
#include "fssr_method.h"

namespace benthic {

bool FssrAvailable() { return false; }

TriangleMesh MeshWithFssr(const PointCloud&, const FssrOptions&, ProgressSink&, FssrStats&) {
  throw InternalError("FSSR is not in this build");
}

}  // namespace benthic
