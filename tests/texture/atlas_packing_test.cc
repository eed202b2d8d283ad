// The shelf packer: every rectangle inside its texture, none overlapping, and a limit too small
// for one chart refused naming the option.
#include "benthic/texture/atlas_packing.h"

#include <gtest/gtest.h>

#include <random>

#include "testing/testing.h"

namespace benthic {
namespace {

bool Overlap(const PlacedRect& a, const Eigen::Vector2i& sa, const PlacedRect& b,
             const Eigen::Vector2i& sb) {
  if (a.atlas != b.atlas) return false;
  return a.origin.x() < b.origin.x() + sb.x() && b.origin.x() < a.origin.x() + sa.x() &&
         a.origin.y() < b.origin.y() + sb.y() && b.origin.y() < a.origin.y() + sa.y();
}

TEST(AtlasPacking, RectanglesLieInsideTheirTexturesWithoutOverlap) {
  std::mt19937 random(5);
  std::uniform_int_distribution<int> side(1, 90);
  std::vector<Eigen::Vector2i> sizes(300);
  for (auto& s : sizes) s = {side(random), side(random)};
  const Packing p = PackRectangles(sizes, 256, "--max-texture-size 256");
  ASSERT_EQ(p.rects.size(), sizes.size());
  EXPECT_GT(p.atlases.size(), 1u);  // about 1.2 M texels do not fit one 256 x 256 texture
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const PlacedRect& r = p.rects[i];
    ASSERT_LT(r.atlas, static_cast<int>(p.atlases.size()));
    EXPECT_GE(r.origin.minCoeff(), 0);
    EXPECT_LE(r.origin.x() + sizes[i].x(), p.atlases[r.atlas].x());
    EXPECT_LE(r.origin.y() + sizes[i].y(), p.atlases[r.atlas].y());
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(Overlap(r, sizes[i], p.rects[j], sizes[j]));
  }
  for (const Eigen::Vector2i& a : p.atlases) {
    EXPECT_LE(a.maxCoeff(), 256);
    EXPECT_EQ(a.y() % 4, 0);
  }
}

TEST(AtlasPacking, OneSmallSetFitsOneTexture) {
  const Packing p = PackRectangles({{10, 10}, {20, 5}, {7, 30}}, 8192, "--max-texture-size 8192");
  EXPECT_EQ(p.atlases.size(), 1u);
  EXPECT_EQ(p.atlases[0].x(), 32);  // the power of two over the widest and over sqrt(area)
}

TEST(AtlasPacking, AChartLargerThanTheLimitIsBadInput) {
  EXPECT_NE(testing::BadInputMessage([] {
              PackRectangles({{10, 10}, {300, 20}}, 256, "--max-texture-size 256");
            }).find("--max-texture-size 256"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
