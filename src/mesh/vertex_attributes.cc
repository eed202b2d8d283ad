// Normals, colours and confidences of the output vertices (vertex_attributes.h).
#include "benthic/mesh/vertex_attributes.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <cmath>

#include "benthic/core/error.h"

namespace benthic {

void SetVertexNormals(TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> sum(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const Eigen::Vector3i& f : mesh.faces) {
    // The cross product's length is twice the area: an area-weighted sum.
    const Eigen::Vector3d n = (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                                  .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    for (int k = 0; k < 3; ++k) sum[f[k]] += n;
  }
  mesh.normals.resize(mesh.vertices.size());
  for (std::size_t v = 0; v < sum.size(); ++v) {
    const double length = sum[v].norm();
    mesh.normals[v] = length > 0 ? Eigen::Vector3f((sum[v] / length).cast<float>())
                                 : Eigen::Vector3f::UnitZ();
  }
}

void SetAttributesFromSamples(TriangleMesh& mesh, const PointCloud& cloud,
                              const SampleIndex& index, ProgressSink& progress) {
  Ensure(cloud.HasScales() && index.size() == cloud.size() && cloud.size() > 0,
         "vertex attributes: an indexed cloud with scales");
  const std::size_t n = mesh.vertices.size();
  const bool colours = cloud.HasColours(), confidences = !mesh.HasConfidences();
  if (colours) mesh.colours.assign(n, Eigen::Vector3f::Zero());
  if (confidences) mesh.confidences.assign(n, 0.0f);
  Progress step(progress, "mesh", "vertex colours and confidence", n);
  const auto weight = [&](const Neighbour& nb) {
    const double r = nb.distance / cloud.scales[nb.index];
    return std::exp(-0.5 * r * r);
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t v = range.begin(); v != range.end(); ++v) {
                        const std::vector<Neighbour> near = index.Nearest(mesh.vertices[v], kColourNeighbours);
                        if (colours) {
                          Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                          double total = 0;
                          for (const Neighbour& nb : near) {
                            sum += weight(nb) * cloud.colours[nb.index].cast<double>();
                            total += weight(nb);
                          }
                          mesh.colours[v] = total > 1e-12 ? Eigen::Vector3f((sum / total).cast<float>())
                                                          : cloud.colours[near.front().index];
                        }
                        if (confidences) {
                          const Neighbour& nearest = near.front();
                          const double c = cloud.HasConfidences() ? cloud.confidences[nearest.index] : 1.0;
                          mesh.confidences[v] = static_cast<float>(c * weight(nearest));
                        }
                      }
                      step.Advance(range.size());
                    });
}

}  // namespace benthic
