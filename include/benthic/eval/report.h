#pragma once
// What benthic-eval writes into --out, each file atomically (docs/eval.md):
//   metrics.json   every figure, the transforms, the options, the colour legend
//   table.md/.csv  one row in the study's layout (System | Mean [m] | Std Dev [m] | ...)
//   errors.ply     the aligned model, vertices coloured by their error (clipped scale)
//   histogram.svg  the distribution of the model -> gt distances
//   heatmap.png    a top-down orthographic render of the error-coloured model, with a colour bar
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "benthic/eval/global_registration.h"
#include "benthic/eval/icp.h"
#include "benthic/eval/model.h"
#include "benthic/eval/poses.h"
#include "benthic/eval/statistics.h"

namespace benthic {

// --gt-visible: the figures over the ground-truth samples the survey's cameras saw.
struct VisibleGtResult {
  std::string poses_path, rig_path;   // the true poses and calibration used
  std::size_t cameras = 0;            // the survey's cameras (left and right of every frame)
  int min_cameras = 2;                // a kept sample is seen by at least this many
  std::size_t samples = 0, kept = 0;  // the ground-truth samples, and those seen
  ErrorStats gt_to_model;             // over the kept samples
  std::vector<ThresholdScore> scores;  // accuracy as over the whole mesh, completeness over
                                       // the kept samples
};

struct EvalResult {
  std::string label, model_path, gt_path, options_json;
  std::string init, scale_mode, crop;
  Sim3d coarse_gt_from_model, gt_from_model;
  std::optional<IcpResult> icp;
  std::optional<GlobalRegistrationResult> global;
  std::size_t model_samples = 0, cropped_out = 0, gt_samples = 0;
  ErrorStats model_to_gt, gt_to_model;
  double hausdorff = 0;
  std::vector<ThresholdScore> scores;
  std::optional<VisibleGtResult> gt_visible;
  std::optional<ErrorStats> photometric;        // RGB distance
  std::optional<ErrorStats> photometric_angle;  // angle between the colours, degrees
  std::optional<ErrorStats> photometric_scaled; // RGB distance after the best gain on the model's
  double photometric_gain = 1;                  // colours (an unknown exposure), and the gain
  std::optional<PoseErrors> poses;
  double clip = 0.12;
  std::vector<double> histogram;  // percent of the model's samples per bin of clip / bins
                                  // (HistogramPercent), the last one at or above the clip
  bool model_is_mesh = false;
};

std::string MetricsJson(const EvalResult& result);

// One run's row of the table, read from its metrics.json text (`source` names it in messages):
// System | Mean [m] | Std Dev [m] (the study's columns), then RMS, Median, P95, Max, Hausdorff,
// the gt -> model mean (completeness), the F-score at each threshold and the fitted scale.
// When any row has --gt-visible figures, the F-scores over the visible ground truth follow the
// whole mesh's ("F@5mm visible", ...; empty in a row without them), before the scale.
struct TableEntry {
  std::vector<double> thresholds;  // metres, the F-score columns
  std::vector<double> values;      // the numeric cells after System, in column order
  std::vector<double> visible_f_scores;  // one per threshold, or empty: no --gt-visible
  std::string label;
  std::string note;  // a row without values (a run that failed or was not run) says why here;
                     // a Note column follows the scale when any row has one
};
TableEntry TableEntryOf(const std::string& metrics_json, const std::string& source);
// Throws BadInput when the rows' thresholds differ.
std::string TableMarkdown(const std::vector<TableEntry>& rows);
std::string TableCsv(const std::vector<TableEntry>& rows);

// `vertex_errors[i]` is NaN for a vertex cropped out (drawn grey).
void WriteErrorsPly(const std::string& path, const Model& aligned_model,
                    const std::vector<double>& vertex_errors, double clip);
// The percent of `errors` in each of `bins` bins from 0 to `clip`, then one more bin for those
// at or above it (and NaN).
std::vector<double> HistogramPercent(const std::vector<double>& errors, double clip, int bins);
std::string HistogramSvg(const std::vector<double>& errors, double clip, int bins,
                         const std::string& title);
// Several runs' histograms on one plot (benthic-run study): one line per series, each a
// HistogramPercent over the same clip and number of bins (BadInput otherwise), with a legend.
struct HistogramSeries {
  std::string label;
  std::vector<double> percent;
};
std::string HistogramsSvg(const std::vector<HistogramSeries>& series, double clip,
                          const std::string& title);
// The RGB raster (rows top to bottom) and its size; WriteHeatmap writes it as PNG.
struct Raster {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};
// The map spans `footprint` (x-y, metres) when given, else the model's own x-y bounds.
Raster RenderHeatmap(const Model& aligned_model, const std::vector<double>& vertex_errors,
                     double clip, int size,
                     const std::optional<Eigen::AlignedBox2d>& footprint = std::nullopt);
void WriteHeatmap(const std::string& path, const Raster& raster);

}  // namespace benthic
