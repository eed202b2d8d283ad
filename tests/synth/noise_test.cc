#include "benthic/synth/noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace benthic {
namespace {

TEST(Noise, HashesAreDeterministicAndSpread) {
  EXPECT_EQ(HashInts(7, 1, 2, 3), HashInts(7, 1, 2, 3));
  EXPECT_NE(HashInts(7, 1, 2, 3), HashInts(8, 1, 2, 3));
  EXPECT_NE(HashInts(7, 1, 2, 3), HashInts(7, 2, 1, 3));
  double sum = 0, sum2 = 0;
  constexpr int kN = 100000;
  for (int i = 0; i < kN; ++i) {
    const double u = HashToUnit(HashInts(1, i));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double g = HashToGaussian(HashInts(2, i), HashInts(3, i));
    sum += g;
    sum2 += g * g;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.02);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.02);
}

TEST(Noise, GradientNoiseIsSmoothZeroOnTheLatticeAndBounded) {
  for (int i = -3; i < 3; ++i) EXPECT_DOUBLE_EQ(GradientNoise2(5, i, 2 * i), 0.0);
  double max_abs = 0, max_step = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.0137 * i, y = 0.0071 * i;
    const double a = GradientNoise2(5, x, y);
    max_abs = std::max(max_abs, std::abs(a));
    max_step = std::max(max_step, std::abs(GradientNoise2(5, x + 1e-4, y) - a));
  }
  EXPECT_LE(max_abs, 1.0);
  EXPECT_GT(max_abs, 0.3);       // not flat
  EXPECT_LT(max_step, 1e-3);     // continuous: a tiny step changes it a tiny amount
}

TEST(Noise, FbmAndSpecklesAreDeterministicAndInRange) {
  for (int i = 0; i < 1000; ++i) {
    const double x = 0.01 * i, y = -0.02 * i;
    const double f = Fbm2(3, x, y, 0.5, 6);
    EXPECT_EQ(f, Fbm2(3, x, y, 0.5, 6));
    EXPECT_LE(std::abs(f), 1.0);
    const double s = Speckles(3, x, y, 100, 0.01);
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
  }
}

}  // namespace
}  // namespace benthic
