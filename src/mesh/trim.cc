// Trimming Poisson's surface by density and by distance to the samples (trim.h).
#include "benthic/mesh/trim.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "benthic/core/error.h"
#include "mesh_arrays.h"

namespace benthic {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

TrimStats TrimToSamples(TriangleMesh& mesh, const std::vector<double>& densities,
                        const PointCloud& cloud, const SampleIndex& index,
                        const TrimOptions& options, double min_scale, ProgressSink& progress) {
  Ensure(densities.size() == mesh.vertices.size(), "trim: one density per vertex");
  Ensure(cloud.HasScales() && index.size() == cloud.size(), "trim: an indexed cloud with scales");
  const std::size_t n = mesh.vertices.size();
  // 0 kept, 1 low density, 2 far.
  std::vector<unsigned char> removed(n, 0);
  const double min_density = Median(densities) - options.density;
  Progress step(progress, "mesh", "trim to the samples", n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t v = range.begin(); v != range.end(); ++v) {
                        if (options.density > 0 && densities[v] < min_density) {
                          removed[v] = 1;
                        } else if (options.distance > 0) {
                          const Neighbour near = index.Nearest(mesh.vertices[v], 1).front();
                          const double scale = std::max<double>(cloud.scales[near.index], min_scale);
                          if (near.distance > options.distance * scale) removed[v] = 2;
                        }
                      }
                      step.Advance(range.size());
                    });
  TrimStats stats;
  for (const unsigned char r : removed) {
    stats.low_density += r == 1;
    stats.far += r == 2;
  }
  const std::size_t before = mesh.faces.size();
  std::erase_if(mesh.faces, [&](const Eigen::Vector3i& f) {
    return removed[f[0]] != 0 || removed[f[1]] != 0 || removed[f[2]] != 0;
  });
  stats.faces_removed = before - mesh.faces.size();
  DropUnusedVertices(mesh);
  return stats;
}

}  // namespace benthic
