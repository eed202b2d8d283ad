#pragma once
// FSSR's implicit function where the surface needs it (fssr_function.h): at every corner of the
// octree's leaves, then along the edges the isosurface put its vertices on, to move each vertex
// onto the function's zero set.
#include <Eigen/Core>
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/mesh/linear_octree.h"
#include "benthic/mesh/octree_isosurface.h"
#include "fssr_samples.h"

namespace benthic {

struct FssrField {
  std::vector<float> values;             // F per corner (octree.corners' order)
  std::vector<float> weights;            // the confidence per corner
  std::vector<Eigen::Vector3f> colours;  // per corner when the samples have colours
};

// Corners are taken in blocks, the corners inside one node two levels above the finest
// (contiguous in Morton order); each block gathers its candidates once.
FssrField EvaluateFssr(const LinearOctree& octree, const FssrSamples& samples,
                       ProgressSink& progress);

// F's confidence, colour and gradient at the edge vertices (colours empty without coloured
// samples; gradients zero where no sample reaches or nothing was evaluated).
struct FssrVertexData {
  std::vector<float> weights;
  std::vector<Eigen::Vector3f> colours;
  std::vector<Eigen::Vector3f> gradients;
};

// Moves each edge vertex of `surface` along its edge towards F's zero set by up to `steps` steps
// of regula falsi (Illinois; bisection while an end of the bracket has only a sign) on F
// evaluated there, fewer once a step moves it by less than a hundredth of its edge; updates its
// t and position (and the centroids'). The vertex's confidence, gradient and colour are F's at
// the last point evaluated. With `steps` 0 vertices keep their place, no gradient, the smaller
// confidence of their corners and their interpolated colour.
FssrVertexData RefineFssrVertices(const LinearOctree& octree, const FssrSamples& samples,
                                  const FssrField& field, int steps, IsoSurface& surface,
                                  ProgressSink& progress);

}  // namespace benthic
