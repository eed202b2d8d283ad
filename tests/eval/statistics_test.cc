// Statistics, threshold scores, sampling, the crop rule and the colour scale.
#include <gtest/gtest.h>

#include "benthic/eval/colour_map.h"
#include "benthic/eval/crop.h"
#include "benthic/eval/sampling.h"
#include "benthic/eval/statistics.h"
#include "eval/shapes.h"

namespace benthic {
namespace {

using namespace benthic::testing;

TEST(Statistics, SummaryOfKnownValues) {
  const ErrorStats s = Summarise({4, 1, 3, 2, 5});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(11.0));
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.p90, 4.6);
  EXPECT_DOUBLE_EQ(s.max, 5);
  std::vector<double> ramp;
  for (int i = 0; i <= 1000; ++i) ramp.push_back(i / 1000.0);
  const ErrorStats r = Summarise(ramp);
  EXPECT_NEAR(r.p95, 0.95, 1e-12);
  EXPECT_NEAR(r.p99, 0.99, 1e-12);
  EXPECT_EQ(Summarise({}).count, 0u);
}

TEST(Statistics, AccuracyCompletenessAndFScore) {
  const ThresholdScore s = ScoreAt({0.001, 0.004, 0.02, 0.03}, {0.001, 0.002, 0.003, 0.1}, 0.005);
  EXPECT_DOUBLE_EQ(s.accuracy, 0.5);
  EXPECT_DOUBLE_EQ(s.completeness, 0.75);
  EXPECT_DOUBLE_EQ(s.f_score, 2 * 0.5 * 0.75 / 1.25);
  EXPECT_DOUBLE_EQ(ScoreAt({1}, {1}, 0.5).f_score, 0);
}

TEST(Sampling, VerticesFirstThenUniformAndDeterministic) {
  const Model m = MakeGrid(2, 1.0, [](double x, double) { return x < 0.5 ? 0.0 : 0.0; });
  const SurfaceSamples a = SampleSurface(m, 40000, 11), b = SampleSurface(m, 40000, 11);
  ASSERT_EQ(a.points.size(), m.vertices.size() + 40000);
  EXPECT_EQ(a.vertex_count, m.vertices.size());
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, SampleSurface(m, 40000, 12).points);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) EXPECT_EQ(a.points[i], m.vertices[i]);
  // Uniform over the area: each quarter of the unit square holds a quarter of the samples.
  int lower_left = 0;
  for (std::size_t i = a.vertex_count; i < a.points.size(); ++i) {
    lower_left += a.points[i].x() < 0.5 && a.points[i].y() < 0.5;
  }
  EXPECT_NEAR(lower_left / 40000.0, 0.25, 0.01);
  EXPECT_DOUBLE_EQ(SurfaceArea(m), 1.0);
}

TEST(Sampling, ColoursAreInterpolated) {
  Model m = MakeGrid(1, 1.0, [](double, double) { return 0.0; });
  m.colours.assign(m.vertices.size(), Eigen::Vector3f(0.2f, 0.4f, 0.6f));
  const SurfaceSamples s = SampleSurface(m, 100, 1);
  ASSERT_EQ(s.colours.size(), s.points.size());
  EXPECT_LT((s.colours.back() - Eigen::Vector3f(0.2f, 0.4f, 0.6f)).norm(), 1e-6);
}

TEST(Crop, KeepsWhatLiesOverTheGroundTruthFootprint) {
  const Model gt = MakeGrid(4, 2.0, [](double, double) { return 0.0; });
  const Footprint f = FootprintOf(gt);
  EXPECT_EQ(f.min, Eigen::Vector2d(0, 0));
  EXPECT_EQ(f.max, Eigen::Vector2d(2, 2));
  const std::vector<bool> keep = CropToFootprint({{1, 1, 50}, {2.1, 1, 0}, {0, 2, -3}}, f);
  EXPECT_EQ(keep, (std::vector<bool>{true, false, true}));
}

TEST(ColourMap, RampAndClip) {
  EXPECT_EQ(ErrorColour(0, 0.12), Eigen::Vector3f(0, 0, 1));
  EXPECT_EQ(ErrorColour(0.06, 0.12), Eigen::Vector3f(0, 1, 0));
  EXPECT_EQ(ErrorColour(0.12, 0.12), Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(ErrorColour(5, 0.12), Eigen::Vector3f(1, 0, 0));
  EXPECT_LT((ErrorColour(0.015, 0.12) - Eigen::Vector3f(0, 0.5, 1)).norm(), 1e-6);
  EXPECT_EQ(ErrorLegend(0.12).size(), 5u);
  EXPECT_DOUBLE_EQ(ErrorLegend(0.12)[2].value, 0.06);
}

}  // namespace
}  // namespace benthic
