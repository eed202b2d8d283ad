#include "benthic/matching/band_estimate.h"

#include <gtest/gtest.h>

#include <random>

#include "benthic/core/error.h"

namespace benthic {
namespace {

TEST(BandEstimate, RecoversTheRowErrorAndDepthRangeDespiteOutliers) {
  const RowOffset truth{2.5, 0.001, -0.004};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> col(0, 1360), row(0, 1024), depth(1.0, 2.0), off(-8, 8);
  std::vector<BandSample> samples;
  for (int i = 0; i < 2000; ++i) {
    RectifiedPoint p;
    p.column = static_cast<float>(col(rng));
    p.row = static_cast<float>(row(rng));
    const bool outlier = i % 10 == 0;
    // Outliers lie anywhere in depth too: they must not widen the range.
    samples.push_back({p, outlier ? off(rng) : truth.At(p), outlier ? 20 * depth(rng) : depth(rng)});
  }
  const BandEstimate e = EstimateBand(samples);
  EXPECT_NEAR(e.offset.a, truth.a, 1e-4);  // float positions
  EXPECT_NEAR(e.offset.b, truth.b, 1e-6);
  EXPECT_NEAR(e.offset.c, truth.c, 1e-6);
  EXPECT_NEAR(e.row_spread_px, 0.1, 1e-9);  // exact rows: the floor of the spread
  EXPECT_GE(e.inliers, 1800);
  EXPECT_NEAR(e.min_depth, 1.0 / 1.5, 0.01);
  EXPECT_NEAR(e.max_depth, 2.0 * 1.5, 0.02);
}

TEST(BandEstimate, TooFewSamplesIsBadInput) {
  EXPECT_THROW(EstimateBand(std::vector<BandSample>(3)), BadInput);
}

}  // namespace
}  // namespace benthic
