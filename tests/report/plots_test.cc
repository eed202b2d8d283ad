// The report's plots on exact inputs: the view from above, the fit of a picture, where
// unregistered frames are placed, the trajectory's SVG coordinates, the histogram's bins.
#include "benthic/report/plots.h"

#include <gtest/gtest.h>

#include <cmath>

namespace benthic {
namespace {

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (part) << "' in\n" << (text)

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(TopView, OfCamerasIsTheirMeanAxes) {
  // A camera looking straight along world +z (identity rotation): forward +z, right +x, down +y.
  const TopView ahead = TopViewOfCameras({Rigid3d(), Rigid3d({1, 0, 0, 0}, {1, 2, 3})});
  EXPECT_NEAR((ahead.forward - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((ahead.right - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((ahead.down - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-15);
  // Cameras looking down world -z (rotated 180 degrees about x): forward -z, right +x, down -y,
  // which is the default view.
  const Rigid3d looking_down(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
                             Eigen::Vector3d::Zero());
  const TopView down = TopViewOfCameras({looking_down});
  const TopView fallback = TopViewOfCameras({});
  for (const TopView& v : {down, fallback}) {
    EXPECT_NEAR((v.forward - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-15);
    EXPECT_NEAR((v.right - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((v.down - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15);
  }
  const Eigen::Vector3d p(1, 2, 3);
  EXPECT_EQ(fallback.Screen(p), Eigen::Vector2d(1, -2));
  EXPECT_EQ(fallback.Depth(p), -3);
  EXPECT_EQ(fallback.Point(fallback.Screen(p), fallback.Depth(p)), p);
}

TEST(FitScreen, SpansTheLongerSide) {
  const ScreenFit fit = FitScreen({0, -1}, {2, 0}, 220, 10);
  EXPECT_DOUBLE_EQ(fit.scale, 100);
  EXPECT_EQ(fit.width, 220);
  EXPECT_EQ(fit.height, 120);
  EXPECT_EQ(fit.Pixel({2, 0}), Eigen::Vector2d(210, 110));
  EXPECT_EQ(fit.ScreenOf({110, 60}), Eigen::Vector2d(1, -0.5));
  const ScreenFit point = FitScreen({3, 3}, {3, 3}, 220, 10);
  EXPECT_DOUBLE_EQ(point.scale, 1);
  EXPECT_EQ(point.width, 20);
  EXPECT_EQ(point.height, 20);
}

TEST(PlaceFrames, PutsUnregisteredFramesBetweenTheirRegisteredNeighbours) {
  const std::vector<SurveyFrame> frames = {{"a", std::nullopt},
                                           {"b", Eigen::Vector3d(0, 0, 0)},
                                           {"c", std::nullopt},
                                           {"d", std::nullopt},
                                           {"e", Eigen::Vector3d(3, 6, 0)},
                                           {"f", std::nullopt}};
  const std::vector<PlacedFrame> placed = PlaceFrames(frames);
  ASSERT_EQ(placed.size(), 6u);
  const Eigen::Vector3d expected[] = {{0, 0, 0}, {0, 0, 0}, {1, 2, 0}, {2, 4, 0}, {3, 6, 0}, {3, 6, 0}};
  const bool registered[] = {false, true, false, false, true, false};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(placed[i].name, frames[i].name);
    EXPECT_EQ(placed[i].registered, registered[i]) << i;
    EXPECT_NEAR((placed[i].position - expected[i]).norm(), 0, 1e-15) << i;
  }
  EXPECT_TRUE(PlaceFrames({{"x", std::nullopt}}).empty());
}

TEST(TrajectorySvg, DrawsEachFrameAtItsPixel) {
  // Default view (x right, y up): screen (x, -y). Bounds (0, -1) .. (2, 0), 220 px, margin 24:
  // scale 86, width max(220, 24 + 55 + 100) = 220, height 48 + 86 = 134.
  const std::vector<PlacedFrame> frames = {{"A", {0, 0, 0}, true},
                                           {"B", {1, 0, 0}, false},
                                           {"C", {2, 0, 0}, true},
                                           {"D", {2, 1, 0}, true}};
  const std::string svg = TrajectorySvg(frames, TopView{}, 220, "m");
  EXPECT_CONTAINS(svg, "width=\"220\" height=\"134\"");
  EXPECT_CONTAINS(svg, "<polyline points=\"24,110 110,110 196,110 196,24\"");
  EXPECT_CONTAINS(svg, "<circle cx=\"24\" cy=\"110\" r=\"8\"");  // the first frame's ring
  EXPECT_CONTAINS(svg, "<circle cx=\"24\" cy=\"110\" r=\"4\" class=\"registered\"");
  EXPECT_CONTAINS(svg, "<circle cx=\"196\" cy=\"110\" r=\"4\" class=\"registered\"");
  EXPECT_CONTAINS(svg, "<circle cx=\"196\" cy=\"24\" r=\"4\" class=\"registered\"");
  EXPECT_EQ(Count(svg, "class=\"registered\""), 3u);
  // B, unregistered, is a cross through (110, 110), 5 px each way.
  EXPECT_EQ(Count(svg, "class=\"unregistered\""), 1u);
  EXPECT_CONTAINS(svg, "<title>B (unregistered)</title><line x1=\"105\" y1=\"105\" x2=\"115\" y2=\"115\"/>");
  // The scale bar: a quarter of 172 px is 0.5 m at 86 px/m: 0.5 m, 43 px.
  EXPECT_CONTAINS(svg, "<line x1=\"24\" y1=\"126\" x2=\"67\" y2=\"126\"");
  EXPECT_CONTAINS(svg, ">0.5 m</text>");
}

TEST(BinValues, CountsEachBinAndTheOverflow) {
  const Histogram h = BinValues({0.1, 0.2, 0.25, 0.9, 1.0, 3.0, -1, std::nan("")}, 4, 1.0);
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{2, 1, 0, 1}));
  EXPECT_EQ(h.overflow, 2u);
  EXPECT_EQ(h.total, 6u);  // the negative and NaN values are not errors
  EXPECT_DOUBLE_EQ(h.mean, (0.1 + 0.2 + 0.25 + 0.9 + 1.0 + 3.0) / 6);
  EXPECT_DOUBLE_EQ(h.median, (0.25 + 0.9) / 2);
}

TEST(HistogramUpper, IsARoundNumberAboveThe99thPercentile) {
  std::vector<double> values;
  for (int i = 0; i <= 100; ++i) values.push_back(0.01 * i);  // p99 = 0.99
  EXPECT_DOUBLE_EQ(HistogramUpper(values), 1.0);
  for (double& v : values) v *= 0.3;  // p99 0.297 -> 0.5
  EXPECT_DOUBLE_EQ(HistogramUpper(values), 0.5);
  for (double& v : values) v *= 0.7;  // p99 0.2079 -> 0.25
  EXPECT_DOUBLE_EQ(HistogramUpper(values), 0.25);
  EXPECT_DOUBLE_EQ(HistogramUpper({}), 1.0);
  EXPECT_DOUBLE_EQ(HistogramUpper({0, 0}), 1.0);
}

TEST(HistogramSvg, HasABarPerBinAndTheOverflowBar) {
  const Histogram h = BinValues({0.1, 0.2, 0.25, 0.9, 1.0, 3.0}, 4, 1.0);
  const std::string svg = HistogramSvg(h, "reprojection error [px]");
  EXPECT_EQ(Count(svg, "fill=\"#4682b4\""), 4u);
  EXPECT_EQ(Count(svg, "fill=\"#d62728\""), 1u);
  // The tallest bars (2 of 6 = 33.3 %) reach the top (34 %); plot height 250 from y = 20.
  // Bar width 560 / 8 = 70: bin 0 at x = 60, the overflow at 60 + 7 * 70 = 550.
  EXPECT_CONTAINS(svg, "<rect x=\"60\" y=\"24.902\" width=\"63\" height=\"245.098\"");
  EXPECT_CONTAINS(svg, "<rect x=\"550\" y=\"24.902\" width=\"63\"");
  EXPECT_CONTAINS(svg, "n = 6, mean 0.908 (dashed), median 0.575 (dotted)");
  EXPECT_CONTAINS(svg, "reprojection error [px]");
}

}  // namespace
}  // namespace benthic
