// The ground-truth depth lookup of stereo_check.h: bilinear between pixel centres, NaN where
// nothing is seen or a depth edge runs between the four pixels.
#include <gtest/gtest.h>

#include <cmath>

#include "benthic/matching/stereo_check.h"

namespace benthic {
namespace {

// A plane z = 2 + 0.01 x + 0.002 y sampled at the pixel centres (x + 0.5, y + 0.5).
DepthMap Plane(int width, int height) {
  DepthMap map{width, height, {}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      map.depth.push_back(static_cast<float>(2 + 0.01 * (x + 0.5) + 0.002 * (y + 0.5)));
    }
  }
  return map;
}

TEST(StereoCheck, BilinearDepthIsExactOnAPlane) {
  const DepthMap map = Plane(8, 6);
  for (const auto& [u, v] : {std::pair{3.2, 2.7}, {0.5, 0.5}, {4.0, 3.0}, {6.9, 4.1}}) {
    EXPECT_NEAR(BilinearDepth(map, u, v, 0.1), 2 + 0.01 * u + 0.002 * v, 1e-6) << u << " " << v;
  }
}

TEST(StereoCheck, BilinearDepthIsNanWithoutGroundTruthOrAcrossAnEdge) {
  DepthMap map = Plane(8, 6);
  map.depth[2 * 8 + 3] = NAN;  // pixel (3, 2): nothing seen
  EXPECT_TRUE(std::isnan(BilinearDepth(map, 3.9, 2.9, 0.1)));
  EXPECT_FALSE(std::isnan(BilinearDepth(map, 5.9, 2.9, 0.1)));
  map.depth[4 * 8 + 6] = 3.0f;  // pixel (6, 4): a step of about 1 m
  EXPECT_TRUE(std::isnan(BilinearDepth(map, 6.2, 4.2, 0.1)));
  EXPECT_FALSE(std::isnan(BilinearDepth(map, 6.2, 4.2, 2.0)));
}

}  // namespace
}  // namespace benthic
