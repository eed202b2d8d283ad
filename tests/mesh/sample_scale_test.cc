// Per-sample scales from the neighbour spacing, on grids of known spacing.
#include "benthic/mesh/sample_scale.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "testing/testing.h"

namespace benthic {
namespace {

using ::testing::HasSubstr;

// An n x n grid of spacing h in the plane z = 0, tilted about x by `tilt` radians.
PointCloud Grid(int n, double h, bool triangular, double tilt = 0) {
  PointCloud cloud;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = h * (i + (triangular && j % 2 == 1 ? 0.5 : 0.0));
      const double y = h * j * (triangular ? std::sqrt(3.0) / 2 : 1.0);
      cloud.positions.emplace_back(x, y * std::cos(tilt), y * std::sin(tilt));
    }
  }
  return cloud;
}

TEST(SampleScale, ASquareGridsScaleIsItsSpacing) {
  const PointCloud cloud = Grid(20, 0.003, false, 0.4);
  const SampleIndex index(cloud.positions);
  const std::vector<float> scales = EstimateSampleScales(cloud, index, "grid.ply");
  ASSERT_EQ(scales.size(), cloud.size());
  for (int j = 1; j < 19; ++j) {
    for (int i = 1; i < 19; ++i) EXPECT_NEAR(scales[j * 20 + i], 0.003, 1e-9) << i << " " << j;
  }
  // A corner has 2 neighbours at h, then 1 at h sqrt(2) and 2 at 2h.
  EXPECT_NEAR(scales[0], 0.003 * (2 + std::sqrt(2.0) + 2) / 4, 1e-9);
}

TEST(SampleScale, ATriangularGridsScaleIsItsSpacing) {
  const PointCloud cloud = Grid(20, 0.01, true);
  const SampleIndex index(cloud.positions);
  const std::vector<float> scales = EstimateSampleScales(cloud, index, "grid.ply");
  for (int j = 2; j < 18; ++j) {
    for (int i = 2; i < 18; ++i) EXPECT_NEAR(scales[j * 20 + i], 0.01, 1e-8);
  }
}

TEST(SampleScale, DuplicatesGetTheMedianScale) {
  PointCloud cloud = Grid(10, 0.002, false);
  for (int k = 0; k < 5; ++k) cloud.positions.emplace_back(0.5, 0.5, 0.5);  // five at one place
  const SampleIndex index(cloud.positions);
  const std::vector<float> scales = EstimateSampleScales(cloud, index, "grid.ply");
  for (std::size_t k = 100; k < 105; ++k) EXPECT_NEAR(scales[k], 0.002, 1e-9);
}

TEST(SampleScale, PointsThatSpanNoDistanceAreBadInput) {
  PointCloud one;
  one.positions.emplace_back(1, 2, 3);
  const SampleIndex index(one.positions);
  EXPECT_THAT(testing::BadInputMessage([&] { EstimateSampleScales(one, index, "one.ply"); }),
              HasSubstr("one.ply: its 1 points do not span any distance"));
}

}  // namespace
}  // namespace benthic
