#pragma once
// Summaries of distance samples: mean, standard deviation (population), RMS, median and
// percentiles (linear interpolation between order statistics), max; and the threshold scores
// of Knapitsch et al.: accuracy (precision) = the fraction of model samples within t of the
// ground truth, completeness (recall) = the fraction of ground-truth samples within t of the
// model, F = 2 a c / (a + c).
#include <vector>

namespace benthic {

struct ErrorStats {
  std::size_t count = 0;
  double mean = 0, std = 0, rms = 0, median = 0, p90 = 0, p95 = 0, p99 = 0, max = 0;
};
ErrorStats Summarise(std::vector<double> values);

// The q-quantile (0..1) of sorted values.
double Quantile(const std::vector<double>& sorted, double q);

struct ThresholdScore {
  double threshold = 0;     // metres
  double accuracy = 0;      // 0..1
  double completeness = 0;  // 0..1
  double f_score = 0;       // 0..1
};
ThresholdScore ScoreAt(const std::vector<double>& model_to_gt,
                       const std::vector<double>& gt_to_model, double threshold);

}  // namespace benthic
