#pragma once
// benthic's multi-view PatchMatch: a depth and normal per pixel of a reference view from a few
// source views, on the CPU. The steps, in order (one file each under src/mvs/):
//
//   1. pyramid     (pm_pyramid):     the views downscaled by 2 per level, cameras scaled with
//                                    them; the planes of a coarse level carried to the next
//   2. views       (pm_views):       each source's homography terms relative to the reference,
//                                    the bilinear patches the cost's inner loop samples
//   3. cost        (pm_cost):        1 - bilaterally weighted NCC over a window, through the
//                                    homography the plane induces in each source; the mean of
//                                    the best `top_views` views that see it; the geometric term
//                                    of the refinement pass
//   4. propagation (pm_propagation): random and seeded planes; red-black sweeps of propagation
//                                    from near and far neighbours and random refinement,
//                                    parallel over the pixels of one colour (oneTBB)
//   5. patchmatch  (patchmatch.cc):  the checks of the problem, the levels, the output map
//
// The result is deterministic for a given `seed`, whatever the thread count: every pixel draws
// from its own random stream (seeded by the seed, the level, the iteration and the pixel), and a
// sweep reads only the other colour's planes. (On one machine: the cost's inner loop has an
// AVX2 version chosen at run time, whose sums round differently from the SSE2 one.)
// docs/mvs-patchmatch.md describes the algorithm, its options and what was measured.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "benthic/camera/camera.h"
#include "benthic/camera/rigid3d.h"
#include "benthic/core/ids.h"
#include "benthic/core/options.h"
#include "benthic/image/depth_map.h"

namespace benthic {

// An undistorted view: a PINHOLE camera in COLMAP's pixel convention (the centre of the top-left
// pixel is (0.5, 0.5)), its pose and its grey image.
struct MvsView {
  Camera camera;             // PINHOLE, camera.width x camera.height == width x height
  Rigid3d cam_from_world;
  int width = 0, height = 0;
  std::vector<float> grey;   // width * height, in [0, 1], rows top to bottom
  ImageId image_id = {};     // copied into the depth map (not Valid(): not known)
  std::string name = {};     // copied into the depth map ("" when not known)
};

struct PatchMatchOptions {
  int window_radius = 5;          // the NCC window reaches this many pixels from its centre
  int window_step = 2;            // one sample every this many pixels of the window
  int iterations = 4;             // red-black iterations per pyramid level...
  int fine_iterations = 2;        // ...but at full resolution after coarser levels
  int levels = 3;                 // pyramid levels (1: full resolution only); each halves
  double sigma_spatial = 5;       // bilateral weight: spatial sigma, pixels
  double sigma_colour = 0.1;      // bilateral weight: grey-value sigma (images in [0, 1])
  int top_views = 3;              // a plane's cost: the mean of its best this many view costs
  double max_cost = 0.5;          // photometric output: pixels whose cost is higher get no depth
  double depth_perturbation = 0.04;  // refinement: relative depth change, halved per iteration
  double normal_perturbation_deg = 20;  // refinement: normal change, halved per iteration
  double max_incidence_deg = 80;  // planes seen more obliquely than this are not tried
  int seed_radius = 1;            // a sparse point seeds the planes this many pixels around it
  bool geometric = true;          // the caller runs the geometric-consistency pass after this one
  int geometric_iterations = 1;   // red-black iterations of the geometric pass
  double geometric_weight = 0.3;  // cost per pixel of forward-backward reprojection error
  double geometric_max_error = 3; // that error is truncated here, pixels
  double geometric_max_cost = 0.8;  // geometric output: the same, on the combined cost
  int seed = 0;                   // of the random planes (the result depends only on it)

  void Register(OptionRegistry& registry);  // names start with pm-; every check is a range
  // Throws BadInput naming the option (--pm-...) when a value is outside its range or the
  // values contradict each other (a window step beyond the radius).
  void Check() const;
};

struct PatchMatchProblem {
  const MvsView* reference = nullptr;
  std::vector<const MvsView*> sources;   // 1 to 32, chosen by the caller; the rig partner first
  std::vector<Eigen::Vector3d> seeds;    // sparse points (world) seen by the reference
  float depth_min = 0, depth_max = 0;    // the depths searched, 0 < depth_min < depth_max
};

// The photometric pass: per pixel of the reference, the depth (along the optical axis), the
// normal (camera coordinates, unit, facing the camera) and a confidence, 1 - cost clamped to
// [0, 1]; NaN depth and normal (confidence 0) where the cost is above max_cost. Throws
// InternalError for a malformed problem (no reference, no or more than 32 sources, an empty
// depth range, a view that is not PINHOLE, whose image does not have its size or has grey values
// outside [0, 1]) and BadInput naming the option for bad options.
DepthMap EstimatePatchMatch(const PatchMatchProblem& problem, const PatchMatchOptions& options);

// The geometric-consistency pass (as in COLMAP's geometric stage, Schönberger et al. 2016): from
// `photometric` (this problem's EstimatePatchMatch map), sweeps again at full resolution with
// each view's cost raised by geometric_weight times its forward-backward reprojection error
// through that source's depth map (truncated at geometric_max_error; a source without a map, or
// without a depth there, counts as truncated). `source_maps` follows problem.sources (nullptr
// where a source has no map); each map has its source's size. Pixels of `photometric` without a
// depth start from random planes. Pixels whose combined cost is above geometric_max_cost get no
// depth; the confidence is 1 - combined cost, clamped. Throws as EstimatePatchMatch does, and
// InternalError when the maps do not match the problem.
DepthMap RefineGeometric(const PatchMatchProblem& problem, const DepthMap& photometric,
                         const std::vector<const DepthMap*>& source_maps,
                         const PatchMatchOptions& options);

}  // namespace benthic
