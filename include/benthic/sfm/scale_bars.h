#pragma once
// Scale bars: known distances between points marked in the images, as survey teams lay bars of
// known length on the seabed; benthic-sfm --scale-bars FILE sets the model's scale from them.
//
// The steps, in order:
//   1. ReadScaleBars     the file (format below), every check done before the stage runs
//   2. MeasureScaleBars  each end triangulated from its observations in the model's registered
//                        images (both cameras of a stereo frame where both are listed): the
//                        linear estimate (sfm/triangulation.h), then Gauss-Newton on the
//                        reprojection error; each bar's length in the model and its expected
//                        error from the observations' sigma_px (the ends' covariances)
//   3. FitScale          the scale s minimising sum_i w_i (s m_i - t_i)^2 over the measured
//                        bars (w_i = 1 / e_i^2, e_i the expected error of s m_i - t_i): with
//                        one bar, t / m; the bars whose residual exceeds 3 e_i are named
//   4. ScaleModel        points, camera centres, frames and the rig's baseline scaled by s
//                        about the world origin (docs/sfm.md says why a rescale rather than a
//                        bundle adjustment with the bars)
//
// The file, YAML (benthic-synth --scale-bars writes one, docs/synth-format.md):
//
//   format: benthic-scale-bars
//   version: 1
//   sigma_px: 0.5            # optional (1): the observations' standard error, pixels
//   bars:
//     - id: "bar-1"          # optional (its position, 1, 2, ...): named in messages
//       length_m: 0.6        # the true distance between the two ends, > 0
//       sigma_m: 0.0002      # optional (0): the true distance's standard error
//       a:                   # the first end: at least two images
//         - {image: left/0003.png, x: 101.25, y: 44.5}
//         - {image: right/0003.png, x: 88.0, y: 45.1}
//       b:
//         - ...
//
// `image` is a project image's name (benthic-init's, relative to the image root); x, y are
// pixels in COLMAP's convention (the centre of the top-left pixel is (0.5, 0.5)).
#include <array>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benthic/model/reconstruction.h"

namespace benthic {

struct ScaleBarObservation {
  std::string image;
  Eigen::Vector2d pixel{0, 0};
};

struct ScaleBar {
  std::string id;
  double length_m = 0;
  double sigma_m = 0;
  std::array<std::vector<ScaleBarObservation>, 2> ends;  // a, b
};

struct ScaleBars {
  std::string path;
  double sigma_px = 1;
  std::vector<ScaleBar> bars;
};

// 1. BadInput naming the file (and the bar) for: a missing or unreadable file, bad YAML,
// another format or a newer version, no bars, a repeated id, a length that is not a positive
// number (NaN, infinite), a negative or non-finite sigma, an end with fewer than two
// observations or one image twice, an image that is not one of `image_names`, a pixel that is
// not finite.
ScaleBars ReadScaleBars(const std::string& path, const std::set<std::string>& image_names);

struct BarMeasurement {
  std::string id;
  double true_m = 0;
  std::array<int, 2> images{0, 0};       // registered images each end was triangulated from
  std::array<double, 2> rms_px{0, 0};    // each end's reprojection error
  bool measured = false;                 // false: an end has fewer than two registered images
  double measured_m = 0;                 // its length in the model before scaling
  double expected_error_m = 0;           // e_i: of the scaled length against the true one
  double residual_m = 0;                 // s m_i - t_i after the fit
  bool disagrees = false;                // |residual| > 3 e_i (with two or more bars)
};

struct ScaleFit {
  double scale = 1;        // s: the model's lengths times s are metres
  double scale_sigma = 0;  // its standard error from the bars' expected errors
  int bars_used = 0;
  std::vector<BarMeasurement> bars;
};

// 2-3. Throws std::runtime_error (exit 1) when no bar can be measured in this model.
ScaleFit FitScaleBars(const Reconstruction& model, const ScaleBars& bars);

// 4. Every length in the model times `scale`.
void ScaleModel(double scale, Reconstruction* model);

// Each bar's figures (info), the bars left out and those that disagree (warnings).
void LogScaleFit(const ScaleFit& fit, const std::string& path);

// The fit as sparse/statistics.json's "scale_bars" object.
std::string ScaleFitJson(const ScaleFit& fit, const std::string& path);

}  // namespace benthic
