#include "benthic/matching/band_estimate.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"

namespace benthic {
namespace {

constexpr std::size_t kMinSamples = 10;

double Quantile(std::vector<double> v, double q) {
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

RowOffset FitRows(const std::vector<BandSample>& samples, const std::vector<bool>& use) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d x(1, samples[i].left.column, samples[i].left.row);
    normal += x * x.transpose();
    rhs += x * samples[i].row_difference;
  }
  // A tiny ridge keeps the slopes at zero when the samples cannot tell them apart.
  normal.diagonal().tail<2>().array() += 1e-9 * (normal(1, 1) + normal(2, 2) + 1);
  const Eigen::Vector3d p = normal.ldlt().solve(rhs);
  return {p[0], p[1], p[2]};
}

}  // namespace

BandEstimate EstimateBand(const std::vector<BandSample>& samples) {
  if (samples.size() < kMinSamples) {
    throw BadInput("only " + std::to_string(samples.size()) +
                   " stereo matches in the first pass: too few to measure the band and the "
                   "depth range (is the calibration right? give --min-depth and --max-depth)");
  }
  BandEstimate e;
  std::vector<bool> use(samples.size(), true);
  for (int round = 0; round < 4; ++round) {
    e.offset = FitRows(samples, use);
    std::vector<double> residuals;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (use[i]) residuals.push_back(std::abs(samples[i].row_difference - e.offset.At(samples[i].left)));
    }
    e.row_spread_px = std::max(0.1, 1.4826 * Quantile(residuals, 0.5));
    if (round == 3) break;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      use[i] = std::abs(samples[i].row_difference - e.offset.At(samples[i].left)) <= 3 * e.row_spread_px;
    }
  }
  std::vector<double> depths;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (std::abs(samples[i].row_difference - e.offset.At(samples[i].left)) <= 3 * e.row_spread_px) {
      depths.push_back(samples[i].depth);
    }
  }
  e.inliers = static_cast<int>(depths.size());
  e.min_depth = Quantile(depths, 0.005) / 1.5;
  e.max_depth = Quantile(depths, 0.995) * 1.5;
  return e;
}

}  // namespace benthic
