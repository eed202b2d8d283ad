#pragma once
// PatchMatch's image pyramid (mvs-internal): each level halves the one before it (2 x 2 box
// average, an odd last row or column dropped) and scales the cameras with it, which is exact in
// COLMAP's pixel convention (coarse pixel x covers fine pixels 2x and 2x + 1, its centre at
// 2x + 1 = 2 (x + 0.5)); and the planes of a coarse level carried to the next finer one.
#include <vector>

#include "benthic/mvs/patchmatch.h"
#include "pm_planes.h"
#include "pm_views.h"

namespace benthic::pm {

struct Level {
  LevelView reference;
  std::vector<LevelView> sources;  // in the problem's order
};

Pinhole PinholeOf(const Camera& camera);  // camera must be PINHOLE
GreyImage Downsample(const GreyImage& image);
Pinhole HalfCamera(const Pinhole& camera);

// The levels used: at most `levels`, fewer where the reference would get smaller than
// `min_size` pixels on a side.
int LevelCount(const MvsView& reference, int levels, int min_size);
// pyramid[0] is the full resolution, pyramid[l] is halved l times.
std::vector<Level> BuildPyramid(const PatchMatchProblem& problem, int count);

// The planes of `coarse` (level l + 1) as the starting planes of level l: each fine pixel takes
// the plane of the coarse pixel over it, its depth re-read on the fine pixel's own ray. A plane
// that leaves [depth_min, depth_max] there, or no longer faces the ray within min_cos, keeps its
// depth and turns to face the camera. Costs are left for the caller to evaluate.
PlaneField UpsamplePlanes(const PlaneField& coarse, const Pinhole& coarse_camera, int width,
                          int height, const Pinhole& fine_camera, float depth_min,
                          float depth_max, float min_cos);

}  // namespace benthic::pm
