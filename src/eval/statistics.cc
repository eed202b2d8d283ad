#include "benthic/eval/statistics.h"

#include <algorithm>
#include <cmath>

namespace benthic {

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return sorted[below] + t * (sorted[above] - sorted[below]);
}

ErrorStats Summarise(std::vector<double> values) {
  ErrorStats s;
  s.count = values.size();
  if (values.empty()) return s;
  // Kahan-free but two-pass: the mean first, then the spread about it.
  long double sum = 0, squares = 0;
  for (double v : values) {
    sum += v;
    squares += static_cast<long double>(v) * v;
  }
  const double n = static_cast<double>(values.size());
  s.mean = static_cast<double>(sum / n);
  long double spread = 0;
  for (double v : values) spread += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(static_cast<double>(spread / n));
  s.rms = std::sqrt(static_cast<double>(squares / n));
  std::sort(values.begin(), values.end());
  s.median = Quantile(values, 0.5);
  s.p90 = Quantile(values, 0.90);
  s.p95 = Quantile(values, 0.95);
  s.p99 = Quantile(values, 0.99);
  s.max = values.back();
  return s;
}

ThresholdScore ScoreAt(const std::vector<double>& model_to_gt,
                       const std::vector<double>& gt_to_model, double threshold) {
  const auto fraction = [&](const std::vector<double>& d) {
    if (d.empty()) return 0.0;
    const auto within = std::count_if(d.begin(), d.end(), [&](double v) { return v < threshold; });
    return static_cast<double>(within) / static_cast<double>(d.size());
  };
  ThresholdScore s;
  s.threshold = threshold;
  s.accuracy = fraction(model_to_gt);
  s.completeness = fraction(gt_to_model);
  const double sum = s.accuracy + s.completeness;
  s.f_score = sum > 0 ? 2 * s.accuracy * s.completeness / sum : 0;
  return s;
}

}  // namespace benthic
