#pragma once
// Scale bars for benthic-synth (--scale-bars N): flat bars lying on the scene's surface as a
// survey team lays them on the seabed, each with a high-contrast target at both ends, painted
// into the scene's albedo so that the renderer draws them like the rest of the scene.
//
// The steps, in order:
//   1. PlaceScaleBars    where: candidate bars on a grid over the scene, in the orientation of
//                        their turn (along x, across, then the diagonals), ranked by the views
//                        whose field of view holds both ends; the first whose ends sit on gently
//                        sloping surface (normal within 20 degrees of up), are seen by the
//                        renderer in at least two views each, and keep clear of the bars before
//   2. PaintScaleBars    the bars into the albedo (and the mesh's vertex colours): a dark strip
//                        between the ends, a disc of four black and white quadrants centred on
//                        each end (the target a user clicks), edges smoothed over one texel
//   3. ObserveScaleBars  for each end, the views that see it (the true camera's field of view
//                        with the target whole inside the image, and the renderer's ray from
//                        the camera centre reaching the end unoccluded) and its pixel there
//                        (COLMAP's convention), with optional Gaussian noise like a user's clicks
//   4. the files: gt/scale_bars.yaml (the truth) and scale_bars.yaml (what a user would hand to
//      benthic-sfm --scale-bars), both described in docs/synth-format.md
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/rig.h"
#include "benthic/synth/renderer.h"
#include "benthic/synth/scene.h"

namespace benthic {

struct SynthScaleBar {
  int id = 0;                            // 1, 2, ...
  std::array<Eigen::Vector3d, 2> ends;   // the targets' centres, on the mesh (world, metres)
  double length_m = 0;                   // |ends[1] - ends[0]|: the true distance
  double width_m = 0;                    // of the painted strip
  double target_radius_m = 0;            // of each end's disc
};

struct ScaleBarObservation {
  std::string image;        // as benthic-init names it: left/0003.png, right/0003.png
  Eigen::Vector2d pixel;    // COLMAP's convention: the top-left pixel's centre is (0.5, 0.5)
};

// observations[bar][end]: every image that sees that end.
using ScaleBarObservations = std::vector<std::array<std::vector<ScaleBarObservation>, 2>>;

// The survey's views as the renderer draws them: the true rig and every frame's pose.
struct SurveyViews {
  const StereoRig& truth;
  const std::vector<Rigid3d>& rig_from_world;
  std::string extension;  // of the image files: ".png" or ".jpg"
};

// The file name of frame `frame`'s images in left/ and right/: 0003.png.
std::string SurveyFrameName(int frame, const std::string& extension);

// 1. `count` bars on `scene`; BadInput naming --scale-bars when fewer places fit.
std::vector<SynthScaleBar> PlaceScaleBars(const Scene& scene, const Renderer& renderer,
                                          const SurveyViews& views, int count);

// 2. Paints the bars into scene->albedo and scene->mesh.colours (the geometry is untouched).
void PaintScaleBars(const std::vector<SynthScaleBar>& bars, Scene* scene);

// 3. Each end's views and pixels; `noise_px` the standard deviation of the added noise (0: the
// exact projections), drawn from `seed`.
ScaleBarObservations ObserveScaleBars(const std::vector<SynthScaleBar>& bars,
                                      const Renderer& renderer, const SurveyViews& views,
                                      double noise_px, std::uint64_t seed);

// 4. The two files' text.
std::string ScaleBarsTruthYaml(const std::vector<SynthScaleBar>& bars,
                               const ScaleBarObservations& observations);
std::string ScaleBarsUserYaml(const std::vector<SynthScaleBar>& bars,
                              const ScaleBarObservations& observations, double sigma_px);

}  // namespace benthic
