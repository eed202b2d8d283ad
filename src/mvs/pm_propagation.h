#pragma once
// PatchMatch's search (mvs-internal): random and seeded starting planes, and the red-black
// sweeps. A sweep updates the pixels of one colour of the checkerboard ((x + y) % 2), in
// parallel over rows (oneTBB); each pixel tries
//   - propagation: from each of 8 neighbour groups (4 near ones, a V of 4 pixels up to 3 away,
//     and 4 far arms of pixels 5 to 15 away, all of the other colour), the plane of the
//     neighbour with the lowest cost, re-read on this pixel's ray;
//   - refinement: a random plane, then the best plane with its depth and its normal perturbed,
//     together and one at a time;
// and keeps the cheapest. Candidates are judged on the views the pixel's plane is best seen in
// (its `top_views` cheapest, re-chosen at every visit), which never favours a worse candidate
// (PlaneCost::EvaluateOn) and saves the other views' costs; the stored costs are then upper
// bounds, made exact by EvaluatePlanes at the end. A sweep reads only planes of the other
// colour, and each pixel draws from its own random stream, so the result does not depend on the
// thread count.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pm_cost.h"
#include "pm_planes.h"

namespace benthic::pm {

struct SweepSettings {
  std::uint64_t seed = 0;
  int pass = 0;                    // 0: photometric, 1: geometric (separate random streams)
  int level = 0;
  int iteration = 0;
  float depth_min = 0, depth_max = 0;
  float min_cos = 0;               // cos(max_incidence): the most oblique plane tried
  float depth_perturbation = 0;    // this iteration's relative depth change
  float normal_perturbation = 0;   // this iteration's normal change (radians)
};

// Random planes (inverse-uniform depths, normals facing the camera); costs are not set.
void RandomPlanes(PlaneField* planes, const Pinhole& camera, const SweepSettings& settings);
// Sets every pixel's cost from its plane.
void EvaluatePlanes(PlaneField* planes, const PlaneCost& cost);
// Each seed (reference camera coordinates) proposes the plane through it facing the camera to
// the pixels within `radius` of its own; a pixel takes it where it costs less than its plane.
void SplatSeeds(PlaneField* planes, const PlaneCost& cost,
                const std::vector<Eigen::Vector3f>& seeds, int radius,
                const SweepSettings& settings);
// One red-black iteration: the sweep of colour 0, then of colour 1.
void Iterate(PlaneField* planes, const PlaneCost& cost, const SweepSettings& settings);

}  // namespace benthic::pm
