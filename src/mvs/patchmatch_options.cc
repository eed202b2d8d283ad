#include <string>

#include "benthic/core/error.h"
#include "benthic/mvs/patchmatch.h"
#include "pm_cost.h"

namespace benthic {

void PatchMatchOptions::Register(OptionRegistry& r) {
  r.Add("pm-window-radius", &window_radius,
        "patchmatch: the NCC window reaches this many pixels from its centre")
      .Range(1, pm::kMaxWindowRadius);
  r.Add("pm-window-step", &window_step,
        "patchmatch: one window sample every this many pixels (at most the radius)")
      .Range(1, pm::kMaxWindowRadius);
  r.Add("pm-iterations", &iterations,
        "patchmatch: red-black iterations at each pyramid level (but full resolution when there "
        "are coarser levels: --pm-fine-iterations)")
      .Range(1, 100);
  r.Add("pm-fine-iterations", &fine_iterations,
        "patchmatch: red-black iterations at full resolution, starting from the coarser level's "
        "planes")
      .Range(1, 100);
  r.Add("pm-levels", &levels,
        "patchmatch: pyramid levels, coarse to fine, each half the size of the next (1: full "
        "resolution only)")
      .Range(1, 8);
  r.Add("pm-sigma-spatial", &sigma_spatial,
        "patchmatch: spatial sigma (pixels) of the NCC's bilateral weights")
      .Positive();
  r.Add("pm-sigma-colour", &sigma_colour,
        "patchmatch: grey-value sigma (images in [0, 1]) of the NCC's bilateral weights")
      .Positive();
  r.Add("pm-top-views", &top_views,
        "patchmatch: a plane's cost is the mean of its best this many source views' costs")
      .Range(1, 32);
  r.Add("pm-max-cost", &max_cost,
        "patchmatch: photometric pass: pixels whose cost (1 - NCC) is higher get no depth")
      .Above(0)
      .AtMost(2);
  r.Add("pm-depth-perturbation", &depth_perturbation,
        "patchmatch: refinement's relative depth change, halved every iteration")
      .Above(0)
      .Below(1);
  r.Add("pm-normal-perturbation", &normal_perturbation_deg,
        "patchmatch: refinement's normal change (degrees), halved every iteration")
      .Above(0)
      .AtMost(90);
  r.Add("pm-max-incidence", &max_incidence_deg,
        "patchmatch: planes seen more obliquely than this (degrees from the viewing ray) are "
        "not tried")
      .Above(0)
      .Below(90);
  r.Add("pm-seed-radius", &seed_radius,
        "patchmatch: each sparse point seeds the planes this many pixels around its own")
      .Range(0, 10);
  r.Add("pm-geometric", &geometric,
        "patchmatch: refine every depth map with the geometric-consistency pass");
  r.Add("pm-geometric-iterations", &geometric_iterations,
        "patchmatch: red-black iterations of the geometric-consistency pass")
      .Range(1, 100);
  r.Add("pm-geometric-weight", &geometric_weight,
        "patchmatch: geometric pass: cost per pixel of forward-backward reprojection error")
      .AtLeast(0);
  r.Add("pm-geometric-max-error", &geometric_max_error,
        "patchmatch: geometric pass: the reprojection error is truncated here (pixels)")
      .Positive();
  r.Add("pm-geometric-max-cost", &geometric_max_cost,
        "patchmatch: geometric pass: pixels whose combined cost (1 - NCC plus the geometric "
        "term) is higher get no depth")
      .Above(0);
  r.Add("pm-seed", &seed, "patchmatch: seed of the random planes; the result depends only on it");
}

void PatchMatchOptions::Check() const {
  OptionRegistry registry;
  PatchMatchOptions copy = *this;
  copy.Register(registry);
  registry.CheckValues();
  if (window_step > window_radius) {
    throw BadInput("--pm-window-step is " + std::to_string(window_step) +
                   "; it must be at most --pm-window-radius, " + std::to_string(window_radius));
  }
}

}  // namespace benthic
