#pragma once
// The report's inline SVG plots: the camera trajectory seen from above and the histogram of
// reprojection errors. Pure functions of their inputs (no files), so the tests check them on
// exact inputs.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "benthic/report/top_view.h"

namespace benthic {

// --- The trajectory ---

// One frame of the survey, in survey order: its left (or only) camera's centre, when it is
// registered.
struct SurveyFrame {
  std::string name;
  std::optional<Eigen::Vector3d> centre;
};

struct PlacedFrame {
  std::string name;
  Eigen::Vector3d position{0, 0, 0};
  bool registered = false;
};

// Every frame gets a position: a registered frame its centre; an unregistered one the point
// between its nearest registered neighbours before and after (in survey order), in proportion
// to its place between them (frame k between i and j: c_i + (k - i) / (j - i) (c_j - c_i));
// before the first or after the last registered frame, that frame's centre. Empty when no frame
// is registered.
std::vector<PlacedFrame> PlaceFrames(const std::vector<SurveyFrame>& frames);

// The frames seen through `view` (top_view.h), fitted into `long_side` pixels with a 24-pixel
// margin (FitScreen): the path through them in survey order (a grey polyline), each registered
// frame a blue circle (r 4) at its pixel, each unregistered one a red cross (two lines through
// its pixel, 5 pixels each way), the first frame's circle or cross ringed in green (r 8), each
// with its name as a <title>; a scale bar in the bottom margin, of a round length (1, 2 or 5
// times a power of ten) up to a quarter of `long_side`, labelled in `unit`. The picture is at
// least 24 + long_side / 4 + 100 pixels wide (for the bar's label; the points keep FitScreen's
// pixels). Coordinates are printed with up to 6 significant digits ("%g").
std::string TrajectorySvg(const std::vector<PlacedFrame>& frames, const TopView& view,
                          int long_side, const std::string& unit);

// --- The histogram ---

struct Histogram {
  double upper = 1;                  // the bins cover [0, upper)
  std::vector<std::size_t> counts;   // bin b: [b, b + 1) * upper / bins
  std::size_t overflow = 0;          // values at or above upper (and NaN or negative: none)
  std::size_t total = 0;
  double mean = 0, median = 0;       // of all the values
};

// `bins` equal bins over [0, upper); a value at or above upper counts in `overflow`.
Histogram BinValues(const std::vector<double>& values, int bins, double upper);
// The histogram's upper end for `values`: the smallest of 1, 2, 2.5 and 5 times a power of ten
// at or above their 99th percentile (linear interpolation between order statistics); 1 when
// there are none or all are 0.
double HistogramUpper(const std::vector<double>& values);

// Bars (steel blue) for the bins and one three bar widths apart (red) for the overflow, heights in percent of the
// total, the mean and median marked by dashed lines, axes with their labels, n.
std::string HistogramSvg(const Histogram& histogram, const std::string& x_label);

}  // namespace benthic
