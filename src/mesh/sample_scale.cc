// Per-sample scales from the neighbour spacing (sample_scale.h).
#include "benthic/mesh/sample_scale.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "benthic/core/error.h"

namespace benthic {

std::vector<float> EstimateSampleScales(const PointCloud& cloud, const SampleIndex& index,
                                        const std::string& path, ProgressSink& progress) {
  const std::size_t n = cloud.size();
  std::vector<float> scales(n, 0.0f);
  Progress step(progress, "mesh", "scales from the neighbour spacing", n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        // The sample itself comes back first (at distance 0); so may duplicates.
                        const std::vector<Neighbour> near =
                            index.Nearest(cloud.positions[i], kScaleNeighbours + 1);
                        double sum = 0;
                        int used = 0;
                        for (const Neighbour& nb : near) {
                          if (nb.index == i || used == kScaleNeighbours) continue;
                          sum += nb.distance;
                          ++used;
                        }
                        scales[i] = used > 0 ? static_cast<float>(sum / used) : 0.0f;
                      }
                      step.Advance(range.size());
                    });
  std::vector<float> positive;
  positive.reserve(n);
  for (const float s : scales) {
    if (s > 0) positive.push_back(s);
  }
  if (positive.empty()) {
    throw BadInput(path + ": its " + std::to_string(n) + " points do not span any distance (one "
                   "point, or all at one place): no surface to mesh");
  }
  std::nth_element(positive.begin(), positive.begin() + positive.size() / 2, positive.end());
  const float median = positive[positive.size() / 2];
  for (float& s : scales) {
    if (!(s > 0)) s = median;
  }
  return scales;
}

}  // namespace benthic
