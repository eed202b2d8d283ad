#include "benthic/mvs/mvs.h"

#include <string>

#include "benthic/core/error.h"

namespace benthic {

void StereoOptions::Register(OptionRegistry& r) {
  r.Add("block-size", &block_size, "stereo engine: SGBM's matching window (pixels, odd)")
      .Range(1, 11);
  r.Add("sgbm-p1", &p1, "stereo engine: SGBM's penalty for a disparity change of one pixel between "
                        "neighbours, per window pixel")
      .AtLeast(0);
  r.Add("sgbm-p2", &p2, "stereo engine: SGBM's penalty for larger disparity changes, per window "
                        "pixel (more than --sgbm-p1)")
      .Positive();
  r.Add("uniqueness", &uniqueness,
        "stereo engine: per cent by which the best matching cost must beat the second best")
      .Range(0, 100);
  r.Add("lr-max-diff", &lr_max_diff,
        "stereo engine: the left-right check's tolerance (pixels; negative: no check)")
      .AtLeast(-1);
  r.Add("speckle-window", &speckle_window,
        "stereo engine: disparity regions of fewer pixels that stand out from their surroundings "
        "are removed (0: off)")
      .AtLeast(0);
  r.Add("speckle-range", &speckle_range,
        "stereo engine: a region stands out when it differs by more than this (pixels)")
      .AtLeast(0);
  r.Add("max-disparities", &max_disparities,
        "stereo engine: the widest disparity search (pixels, a multiple of 16 is used)")
      .Range(16, 4096);
  r.Add("match-width", &match_width,
        "stereo engine: SGBM matches the rectified images scaled down to at most this width "
        "(pixels), where its windows see faint texture; the refinement then works at full size")
      .Range(64, 100000);
  r.Add("contrast-window", &contrast_window,
        "stereo engine: window (pixels) of the local contrast normalisation SGBM matches on, so "
        "that faint texture counts (0: the plain grey levels)")
      .Range(0, 101);
  r.Add("refine-radius", &refine_radius,
        "stereo engine: window radius of the sub-pixel refinement (0: SGBM's own parabola fit)")
      .Range(0, 7);
  r.Add("min-ncc", &min_ncc,
        "stereo engine: refined windows whose normalised cross-correlation is lower are dropped")
      .Range(-1, 1);
}

void MvsOptions::Register(OptionRegistry& r) {
  r.AddChoice("engine", &engine, {"auto", "stereo", "patchmatch"},
              "stereo: each frame's own pair, rectified, by semi-global matching; patchmatch: "
              "every image by multi-view PatchMatch against its neighbours (mono models, or all "
              "views of a stereo one); auto: stereo for a stereo model, else patchmatch");
  r.Add("image-range", &image_range,
        "FIRST:END: compute only these reference views' depth maps (0-based, END excluded), to "
        "share a survey between runs; filtering and fusion run once all maps exist");
  r.Add("neighbours", &neighbours,
        "views each depth map is checked against and fused with (the most shared sparse points), "
        "and PatchMatch's source views")
      .Range(1, 32);
  r.Add("min-angle", &min_angle_deg,
        "triangulation angle (degrees) from which a neighbour's shared points count fully")
      .Positive();
  r.Add("range-margin", &range_margin,
        "the depth search's widening beyond the view's sparse points (0.2: 20 % nearer and "
        "farther)")
      .Range(0, 0.9);
  stereo.Register(r);
  patchmatch.Register(r);
  r.Add("min-consistent", &filter.min_consistent,
        "neighbouring depth maps that must agree with a depth for it to be kept (0: none)")
      .Range(0, 64);
  r.Add("depth-tolerance", &filter.depth_tolerance,
        "relative depth difference within which two depth maps agree (check and fusion)")
      .Above(0)
      .Below(1);
  r.Add("keep-unseen", &filter.keep_unseen,
        "keep depths that fall in no neighbouring view's image (the ends of a survey) without "
        "the check");
  r.Add("max-depth", &filter.max_depth, "drop depths beyond this (metres; 0: no limit)").AtLeast(0);
  r.Add("median-radius", &filter.median_radius,
        "median filter of the kept depths (radius in pixels; 0: off)")
      .Range(0, 5);
  r.Add("min-views", &fusion.min_views, "fused points seen by fewer images are dropped")
      .Range(1, 64);
  r.Add("max-normal-angle", &fusion.max_normal_angle_deg,
        "fusion: the largest angle (degrees) between the normals of pixels merged into a point")
      .Range(0, 180);
}

void MvsOptions::Check() const {
  if (stereo.block_size % 2 == 0) {
    throw BadInput("--block-size " + std::to_string(stereo.block_size) + ": must be odd");
  }
  if (!(stereo.p2 > stereo.p1)) {
    throw BadInput("--sgbm-p2 must be more than --sgbm-p1 (SGBM's larger-jump penalty)");
  }
  patchmatch.Check();
}

}  // namespace benthic
