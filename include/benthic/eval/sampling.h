#pragma once
// The points at which distances are measured: every vertex, then `area_samples` points spread
// uniformly over the surface (a face is chosen with probability proportional to its area, then
// a uniform point in it). Seeded: the same model, count and seed give the same points on every
// machine and thread count. A point cloud gives its points only.
#include <cstdint>
#include <vector>

#include "benthic/eval/model.h"

namespace benthic {

struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;   // the vertices first, in order, then area samples
  std::vector<Eigen::Vector3f> colours;  // the texture's colour at the point (a vertex: the mean
                                         // of its corners'), else the interpolated vertex
                                         // colours; empty when the model has neither; NaN
                                         // where the model has no colour (untextured faces)
  std::size_t vertex_count = 0;          // how many of `points` are the vertices
};

SurfaceSamples SampleSurface(const Model& model, std::size_t area_samples, std::uint64_t seed);

// The total area of the triangles (m^2).
double SurfaceArea(const Model& model);

}  // namespace benthic
