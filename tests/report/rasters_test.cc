// The report's pictures on exact inputs: the coverage map's pixels and colours, the ray-cast
// mesh view (colour, shading, occlusion, depth colours), the thumbnail's box filter.
#include "benthic/report/rasters.h"

#include <gtest/gtest.h>

#include <cmath>

#include "benthic/image/image.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

std::array<int, 3> Pixel(const RgbRaster& r, int x, int y) {
  const std::uint8_t* p = r.At(x, y);
  return {p[0], p[1], p[2]};
}

std::array<int, 3> Rgb(const Eigen::Vector3f& c, double shade = 1) {
  return {static_cast<int>(std::lround(c.x() * shade * 255)),
          static_cast<int>(std::lround(c.y() * shade * 255)),
          static_cast<int>(std::lround(c.z() * shade * 255))};
}

TEST(ViewsColour, TenColoursThenTheLast) {
  EXPECT_NE(ViewsColour(1), ViewsColour(2));
  EXPECT_EQ(ViewsColour(10), ViewsColour(250));
  EXPECT_NE(ViewsColour(9), ViewsColour(10));
  EXPECT_EQ(ViewsColour(0), Eigen::Vector3f(0.6f, 0.6f, 0.6f));
}

TEST(CoverageRaster, DrawsEachPointAtItsPixelWithTheMostViews) {
  // Default view: screen (x, -y). Bounds (0, -1) .. (1, 0), 66 px, margin 8: 50 px per unit,
  // a 66 x 66 map. Points of fewer than 20 000 drawn are 3 x 3 squares.
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 1, 0}, {1, 1, 5}, {0.5, 0.5, 0}};
  const RgbRaster r = CoverageRaster(points, {1, 2, 7, 3}, TopView{}, 66, 100);
  ASSERT_EQ(r.width, 66);
  ASSERT_EQ(r.height, 66);
  EXPECT_EQ(Pixel(r, 8, 58), Rgb(ViewsColour(1)));  // (0, 0): pixel (8, 58)
  EXPECT_EQ(Pixel(r, 7, 57), Rgb(ViewsColour(1)));
  EXPECT_EQ(Pixel(r, 58, 8), Rgb(ViewsColour(7)));  // (1, 1) twice: the most views
  EXPECT_EQ(Pixel(r, 33, 33), Rgb(ViewsColour(3)));
  EXPECT_EQ(Pixel(r, 20, 20), (std::array<int, 3>{255, 255, 255}));
  // At most 2 of the 4 points: every second one (views 1 and 7).
  const RgbRaster half = CoverageRaster(points, {1, 2, 7, 3}, TopView{}, 66, 2);
  EXPECT_EQ(Pixel(half, 8, 58), Rgb(ViewsColour(1)));
  EXPECT_EQ(Pixel(half, 58, 8), Rgb(ViewsColour(7)));
}

// A unit square at height `z`, red, as two triangles.
void AddSquare(TriangleMesh& mesh, double x0, double y0, double size, double z,
               const Eigen::Vector3f& colour) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
    mesh.vertices.emplace_back(x0 + dx * size, y0 + dy * size, z);
    mesh.colours.push_back(colour);
  }
  mesh.faces.emplace_back(base, base + 1, base + 2);
  mesh.faces.emplace_back(base, base + 2, base + 3);
}

TEST(RenderMeshView, ShadesTheNearestSurfaceWithItsColours) {
  // A red floor at z = 0 over [0, 2]^2 and a green square at z = 1 over [0.5, 1]^2, seen from
  // above (default view, looking down -z): 2 units over 64 - 16 px, 24 px per unit.
  TriangleMesh mesh;
  AddSquare(mesh, 0, 0, 2, 0, {1, 0, 0});
  AddSquare(mesh, 0.5, 0.5, 0.5, 1, {0, 1, 0});
  const RgbRaster r = RenderMeshView(mesh, TopView{}, 64);
  ASSERT_EQ(r.width, 64);
  ASSERT_EQ(r.height, 64);
  // n = (0, 0, 1), l = unit(0.5 - 0.5 ... ): -forward - right/2 - down/2 = (-0.5, 0.5, 1) / |.|
  const double shade = 0.35 + 0.65 / std::sqrt(1.5);
  EXPECT_EQ(Pixel(r, 50, 10), Rgb({1, 0, 0}, shade));  // the floor: x 1.77, y 1.77
  // x = 0.75, y = 0.75: pixel (8 + 18, 8 + 1.25 * 24) = (26, 38): the green square above.
  EXPECT_EQ(Pixel(r, 26, 38), Rgb({0, 1, 0}, shade));
  EXPECT_EQ(Pixel(r, 2, 2), (std::array<int, 3>{235, 235, 235}));  // the margin: background
  // Without vertex colours: the nearest surface sand, the furthest dark blue.
  mesh.colours.clear();
  const RgbRaster depth = RenderMeshView(mesh, TopView{}, 64);
  EXPECT_EQ(Pixel(depth, 26, 38), Rgb({0.93f, 0.85f, 0.62f}, shade));
  EXPECT_EQ(Pixel(depth, 50, 10), Rgb({0.08f, 0.20f, 0.45f}, shade));
}

TEST(Thumbnail, AveragesEachFootprint) {
  ScratchDir dir;
  const std::string path = dir / "grey.png";
  WriteTestImage(path, 6, 4, 3);
  const Image image = ReadImage(path);
  const RgbRaster t = Thumbnail(image, 4);  // 6 -> 4: footprints of 1.5 pixels
  ASSERT_EQ(t.width, 4);
  ASSERT_EQ(t.height, 3);  // 4 * 4 / 6 = 2.67 -> 3
  // Output (1, 0) covers x in [1.5, 3) and y in [0, 1.333): weights 0.5 and 1 along x,
  // 1 and 1/3 along y.
  const int c = image.Channels();
  const auto at = [&](int x, int y, int ch) {
    return image.Pixels()[(static_cast<std::size_t>(y) * 6 + x) * c + (c >= 3 ? ch : 0)];
  };
  for (int ch = 0; ch < 3; ++ch) {
    const double sum = 0.5 * at(1, 0, ch) + at(2, 0, ch) + (0.5 * at(1, 1, ch) + at(2, 1, ch)) / 3;
    EXPECT_NEAR(t.At(1, 0)[ch], sum / (1.5 * 4.0 / 3) * 255, 0.5 + 1e-9) << ch;  // rounded
  }
  const RgbRaster same = Thumbnail(image, 100);  // never enlarged
  EXPECT_EQ(same.width, 6);
  EXPECT_EQ(same.height, 4);
  EXPECT_EQ(same.At(5, 3)[0], std::lround(at(5, 3, 0) * 255));
}

}  // namespace
}  // namespace benthic
