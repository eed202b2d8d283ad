// The bilinear sampler of image/sampling.h: exact on planes, COLMAP's pixel convention, and its
// three behaviours at the border.
#include "benthic/image/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace benthic {
namespace {

// v = 10 + 2 x + 30 y + 100 c at the centre of pixel (x, y) (OpenCV's convention): every value
// is exact in float and in unsigned char, and bilinear interpolation of a plane is the plane.
template <typename T>
std::vector<T> Plane(int width, int height, int channels) {
  std::vector<T> v;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) v.push_back(static_cast<T>(10 + 2 * x + 30 * y + 100 * c));
    }
  }
  return v;
}

double PlaneAt(double x, double y, int c) { return 10 + 2 * x + 30 * y + 100 * c; }

TEST(Sampling, BilinearBlendIsThePlaneAndTheCornersAtTheCorners) {
  EXPECT_EQ(BilinearBlend<double>(1, 2, 3, 4, 0, 0), 1);
  EXPECT_EQ(BilinearBlend<double>(1, 2, 3, 4, 1, 0), 2);
  EXPECT_EQ(BilinearBlend<double>(1, 2, 3, 4, 0, 1), 3);
  EXPECT_EQ(BilinearBlend<double>(1, 2, 3, 4, 1, 1), 4);
  EXPECT_EQ(BilinearBlend<double>(1, 2, 3, 4, 0.5, 0.5), 2.5);
  const Eigen::Vector2d v = BilinearBlend<Eigen::Vector2d>({0, 0}, {1, 0}, {0, 1}, {1, 1}, 0.25, 0.75);
  EXPECT_EQ(v, Eigen::Vector2d(0.25, 0.75));
}

TEST(Sampling, PositionsAreColmapPixels) {
  const std::vector<unsigned char> pixels = Plane<unsigned char>(4, 3, 1);
  const PixelGrid<unsigned char> grid{pixels.data(), 4, 3, 1};
  // COLMAP's (1.5, 0.5) is the centre of pixel (1, 0).
  EXPECT_EQ(SampleOrNan(grid, {1.5, 0.5}), 12);
  EXPECT_EQ(SampleClamped(grid, {1.5, 0.5}), 12);
  EXPECT_EQ(SampleOrNan(grid, {2.25, 1.75}), PlaneAt(1.75, 1.25, 0));
  EXPECT_EQ(SampleClamped(grid, {2.25, 1.75}), PlaneAt(1.75, 1.25, 0));
}

TEST(Sampling, OrNanIsNanWhereAPixelOfTheFourIsOutside) {
  const std::vector<float> pixels = Plane<float>(4, 3, 2);
  const PixelGrid<float> grid{pixels.data(), 4, 3, 2};
  EXPECT_EQ(SampleOrNan(grid, {0.5, 0.5}, 1), PlaneAt(0, 0, 1));
  EXPECT_NEAR(SampleOrNan(grid, {3.49, 2.49}, 1), PlaneAt(2.99, 1.99, 1), 1e-12);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.49, 1), Eigen::Vector2d(1, 0.49),
                                  Eigen::Vector2d(3.5, 1), Eigen::Vector2d(1, 2.5),
                                  Eigen::Vector2d(-5, 1), Eigen::Vector2d(1, 9)}) {
    EXPECT_TRUE(std::isnan(SampleOrNan(grid, p))) << p.transpose();
  }
}

TEST(Sampling, ClampedTakesTheNearestPointOfTheRectangleOfPixelCentres) {
  const std::vector<float> pixels = Plane<float>(4, 3, 3);
  const PixelGrid<float> grid{pixels.data(), 4, 3, 3};
  EXPECT_EQ(SampleClamped(grid, {3.5, 2.5}, 2), PlaneAt(3, 2, 2));  // the last pixel's centre
  EXPECT_EQ(SampleClamped(grid, {9.0, 2.0}, 0), PlaneAt(3, 1.5, 0));
  EXPECT_EQ(SampleClamped(grid, {-3.0, -1.0}, 1), PlaneAt(0, 0, 1));
  EXPECT_EQ(SampleClamped(grid, {2.0, -1.0}, 0), PlaneAt(1.5, 0, 0));
  // A one-pixel image is its pixel everywhere.
  const float one = 7;
  EXPECT_EQ(SampleClamped(PixelGrid<float>{&one, 1, 1, 1}, {0.2, 4.0}), 7);
}

TEST(Sampling, NeighboursRepeatTheBorderAndKeepTheWeightsOfTheCell) {
  const std::vector<float> pixels = Plane<float>(4, 3, 1);
  const PixelGrid<float> grid{pixels.data(), 4, 3, 1};
  const Neighbours<float> inside = NeighboursAt(grid, {1.75, 2.0});
  EXPECT_EQ(inside.value[0], PlaneAt(1, 1, 0));
  EXPECT_EQ(inside.value[1], PlaneAt(2, 1, 0));
  EXPECT_EQ(inside.value[2], PlaneAt(1, 2, 0));
  EXPECT_EQ(inside.value[3], PlaneAt(2, 2, 0));
  EXPECT_EQ(inside.fx, 0.25);
  EXPECT_EQ(inside.fy, 0.5);
  EXPECT_EQ(Bilinear(inside), PlaneAt(1.25, 1.5, 0));
  const Neighbours<float> corner = NeighboursAt(grid, {4.0, 0.25});  // x0 = 3, y0 = -1
  for (float v : corner.value) EXPECT_EQ(v, PlaneAt(3, 0, 0));
  EXPECT_EQ(corner.fx, 0.5);
  EXPECT_EQ(corner.fy, 0.75);
}

TEST(Sampling, GridsOfImages) {
  GreyImage8 grey{3, 2, {1, 2, 3, 4, 5, 6}};
  const PixelGrid<unsigned char> g = GridOf(grey);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.channels, 1);
  EXPECT_EQ(g.At(2, 1), 6);
}

}  // namespace
}  // namespace benthic
