#include "benthic/texture/photo_consistency.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace benthic {
namespace {

constexpr double kBrightnessTolerance = 0.916;  // log 2.5
constexpr double kChromaTolerance = 0.35;
constexpr double kMadScale = 1.4826;            // MAD to a normal's standard deviation
constexpr float kDark = 1e-4f;                  // linear floor before the logarithms

double Median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2) return v[mid];
  const double upper = v[mid];
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + mid));
}

}  // namespace

std::vector<int> InconsistentViews(const std::vector<Eigen::Vector3f>& colours,
                                   const ConsistencyOptions& options) {
  const std::size_t n = colours.size();
  if (static_cast<int>(n) < options.min_views) return {};
  std::array<std::vector<double>, 3> coords;
  for (const Eigen::Vector3f& c : colours) {
    const Eigen::Vector3f x = c.cwiseMax(kDark);
    coords[0].push_back(std::log((x[0] + x[1] + x[2]) / 3));
    coords[1].push_back(std::log(x[0] / x[1]));
    coords[2].push_back(std::log(x[2] / x[1]));
  }
  std::vector<double> score(n, 0);  // the largest deviation over its threshold
  for (int k = 0; k < 3; ++k) {
    const double median = Median(coords[k]);
    std::vector<double> deviation(n);
    for (std::size_t i = 0; i < n; ++i) deviation[i] = std::abs(coords[k][i] - median);
    const double tolerance =
        options.tolerance_factor * (k == 0 ? kBrightnessTolerance : kChromaTolerance);
    const double threshold = std::max(tolerance, 3 * kMadScale * Median(deviation));
    for (std::size_t i = 0; i < n; ++i) score[i] = std::max(score[i], deviation[i] / threshold);
  }
  std::vector<int> outliers;
  for (std::size_t i = 0; i < n; ++i) {
    if (score[i] > 1) outliers.push_back(static_cast<int>(i));
  }
  std::sort(outliers.begin(), outliers.end(), [&](int a, int b) {
    return score[a] != score[b] ? score[a] > score[b] : a < b;
  });
  if (outliers.size() > n / 2) outliers.resize(n / 2);
  std::sort(outliers.begin(), outliers.end());
  return outliers;
}

std::size_t RejectInconsistentViews(FaceObservations& observations,
                                    const ConsistencyOptions& options) {
  std::atomic<std::size_t> removed{0};
  tbb::parallel_for(std::size_t{0}, observations.faces.size(), [&](std::size_t f) {
    std::vector<FaceObservation>& list = observations.faces[f];
    std::vector<Eigen::Vector3f> colours;
    for (const FaceObservation& o : list) colours.push_back(o.colour);
    const std::vector<int> outliers = InconsistentViews(colours, options);
    for (auto it = outliers.rbegin(); it != outliers.rend(); ++it) list.erase(list.begin() + *it);
    removed += outliers.size();
  });
  return removed;
}

}  // namespace benthic
