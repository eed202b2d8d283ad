#pragma once
// FSSR's implicit function at a point (Fuhrmann and Goesele 2014; docs/mesh.md "FSSR"): the
// samples' basis functions weighted by their weight functions and confidences, normalised by
// the summed weight, which is the confidence; and the colour, weighted the same way. Points are
// evaluated in groups: a group first gathers (Gather) the samples whose support can reach its
// box, level by level from the sample buckets, then each point sums those candidates.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "fssr_samples.h"

namespace benthic {

// The samples that may reach a box, grouped by level, finest first (structure of arrays).
struct FssrCandidates {
  std::vector<float> x, y, z, nx, ny, nz, inv_scale, confidence, basis, r, g, b;
  std::vector<std::size_t> group_begin;  // group k is [group_begin[k], group_begin[k + 1])
  std::vector<int> group_level;
  bool colours = false;

  std::size_t Size() const { return x.size(); }
};

// F's value where no sample reaches but one is near (the sign only; see FssrValue).
inline constexpr float kUnreachedSide = 1e-30f;

struct FssrValue {
  // F: below zero behind the samples. Where no sample reaches p (weight 0): +-kUnreachedSide on
  // the side of the nearest candidate's tangent plane, 0 when there is no candidate.
  float value = 0;
  float weight = 0;  // the confidence
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();
  Eigen::Vector3f gradient = Eigen::Vector3f::Zero();  // of F, when asked for
};

// The candidates for the box [lo, hi] (metres, relative to the cube's origin).
void GatherFssrCandidates(const FssrSamples& samples, const SampleBuckets& buckets,
                          const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                          FssrCandidates& candidates);

// F, its confidence, colour and, when `gradient`, F's gradient at p (inside the box the
// candidates were gathered for).
FssrValue EvaluateFssrAt(const FssrCandidates& candidates, const Eigen::Vector3f& p,
                         bool gradient = false);

}  // namespace benthic
