#pragma once
// Exact test inputs for the meshers: an oriented point cloud sampled from a known surface (a
// triangle mesh, e.g. benthic-synth's gt/mesh.ply), with Gaussian noise along the normal and a
// per-point scale, shared by the tests and benchmarks/mesh.
#include <cstdint>

#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct SurfaceSampling {
  double spacing = 0.002;  // metres: area / spacing^2 samples, uniform over the surface
  double noise = 0;        // metres: the standard deviation of the offset along the normal
  std::uint64_t seed = 1;  // the same mesh, options and seed give the same cloud
};

// Samples, each on a face chosen with probability proportional to its area, at a uniform point
// in it, moved along the face's normal (right-hand rule) by the noise. Normals are the face's,
// scales the spacing, colours interpolated from the vertices' when the mesh has them,
// confidences 1. InternalError when the mesh has no area.
PointCloud SampleOrientedPoints(const TriangleMesh& mesh, const SurfaceSampling& sampling);

}  // namespace benthic
