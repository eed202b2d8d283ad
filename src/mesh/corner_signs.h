#pragma once
// The sign of FSSR's implicit function where no sample reaches (fssr.h, docs/mesh.md "FSSR").
// There F is unknown, and a fixed sign would make a false surface along the edge of the samples'
// support (behind a seabed, inside an object): a leaf holding both that and the true surface
// closes loops through both, so removing the false one by its zero confidence would cut holes in
// the true one. So an unreached corner with a sample near (a candidate of its block) takes the
// side of the nearest sample's tangent plane it lies on (EvaluateFssrAt, +-kUnreachedSide), and
// one without (value 0) the sign of the nearest such corner along the leaves' edges (Dijkstra's
// shortest paths over the edge lengths, from all of them at once, never through a reached
// corner; ties go to the path found first, in a fixed order); corners no path reaches are
// outside. Reached corners are no sources: one on the surface, tangent to a coarse leaf (a
// sphere's pole), would carry its arbitrary sign down that leaf's long edges. Inside and outside
// then meet only far from the samples, where the confidence is 0.
#include <cstddef>
#include <span>

#include "benthic/mesh/linear_octree.h"

namespace benthic {

// Sets values[i] to +-kUnreachedSide (fssr_function.h) for every corner with weights[i] == 0
// and values[i] == 0; returns the number of corners with weight 0. Deterministic (the same for
// any thread count).
std::size_t SpreadSigns(const LinearOctree& octree, std::span<const float> weights,
                        std::span<float> values);

}  // namespace benthic
