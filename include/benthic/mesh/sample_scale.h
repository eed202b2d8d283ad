#pragma once
// A per-sample scale (metres: the sample's footprint on the surface, geometry/point_cloud.h) for
// a cloud that has none (a COLMAP fused.ply, a laser scan): the mean distance to its
// kScaleNeighbours nearest other samples, which is the spacing of a regular grid (square or
// triangular) exactly. FSSR needs a scale per sample; Poisson's trimming uses it too.
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/mesh/sample_index.h"

namespace benthic {

inline constexpr int kScaleNeighbours = 4;

// One scale per sample of `cloud` (indexed by `index`, built on its positions). A sample whose
// neighbours all sit on it (duplicates) gets the median of the others' scales; a cloud of one
// point, or of duplicates only, is BadInput naming `path`.
std::vector<float> EstimateSampleScales(const PointCloud& cloud, const SampleIndex& index,
                                        const std::string& path,
                                        ProgressSink& progress = NoProgress());

}  // namespace benthic
