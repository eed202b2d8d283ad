#pragma once
// What benthic-eval writes into --out, each file atomically (docs/eval.md):
//   metrics.json   every figure, the transforms, the options, the colour legend
//   table.md/.csv  one row in the study's layout (System | Mean [m] | Std Dev [m] | ...)
//   errors.ply     the aligned model, vertices coloured by their error (clipped scale)
//   histogram.svg  the distribution of the model -> gt distances
//   heatmap.png    a top-down orthographic render of the error-coloured model, with a colour bar
#include <optional>
#include <string>
#include <vector>

#include "benthic/eval/global_registration.h"
#include "benthic/eval/icp.h"
#include "benthic/eval/model.h"
#include "benthic/eval/poses.h"
#include "benthic/eval/statistics.h"

namespace benthic {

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
  std::optional<ErrorStats> photometric;
  std::optional<PoseErrors> poses;
  double clip = 0.12;
  bool model_is_mesh = false;
};

std::string MetricsJson(const EvalResult& result);

// One run's row of the table, read from its metrics.json text (`source` names it in messages):
// System | Mean [m] | Std Dev [m] (the study's columns), then RMS, Median, P95, Max, Hausdorff,
// the gt -> model mean (completeness), the F-score at each threshold and the fitted scale.
struct TableEntry {
  std::vector<double> thresholds;  // metres, the F-score columns
  std::vector<double> values;      // the numeric cells after System, in column order
  std::string label;
};
TableEntry TableEntryOf(const std::string& metrics_json, const std::string& source);
// Throws BadInput when the rows' thresholds differ.
std::string TableMarkdown(const std::vector<TableEntry>& rows);
std::string TableCsv(const std::vector<TableEntry>& rows);

// `vertex_errors[i]` is NaN for a vertex cropped out (drawn grey).
void WriteErrorsPly(const std::string& path, const Model& aligned_model,
                    const std::vector<double>& vertex_errors, double clip);
std::string HistogramSvg(const std::vector<double>& errors, double clip, int bins,
                         const std::string& title);
// The RGB raster (rows top to bottom) and its size; WriteHeatmap writes it as PNG.
struct Raster {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};
Raster RenderHeatmap(const Model& aligned_model, const std::vector<double>& vertex_errors,
                     double clip, int size);
void WriteHeatmap(const std::string& path, const Raster& raster);

}  // namespace benthic
