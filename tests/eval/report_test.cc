// The reports: metrics.json and the table made from it, errors.ply colours, the histogram's
// bars and the heatmap's pixels.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <cmath>
#include <limits>
#include <regex>

#include "benthic/eval/colour_map.h"
#include "benthic/eval/report.h"
#include "eval/shapes.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

EvalResult Result(const std::string& label, double mean) {
  EvalResult r;
  r.label = label;
  r.init = "identity";
  r.scale_mode = "fixed";
  r.crop = "none";
  r.model_to_gt.mean = mean;
  r.model_to_gt.std = 0.02;
  r.model_to_gt.max = 0.3;
  r.gt_to_model.max = 0.4;
  r.hausdorff = 0.4;
  r.scores = {{0.005, 0.1, 0.2, 0.1333}, {0.01, 0.5, 0.5, 0.5}};
  r.gt_from_model.scale = 1.25;
  return r;
}

TEST(Report, MetricsJsonCarriesTheFiguresAndTheLegend) {
  const nlohmann::json j = nlohmann::json::parse(MetricsJson(Result("stereo", 0.021)));
  EXPECT_EQ(j["format"], "benthic-eval-metrics");
  EXPECT_EQ(j["version"], 1);
  EXPECT_DOUBLE_EQ(j["model_to_gt"]["mean"].get<double>(), 0.021);
  EXPECT_DOUBLE_EQ(j["hausdorff"]["symmetric"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(j["alignment"]["gt_from_model"]["scale"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(j["legend"]["clip_m"].get<double>(), 0.12);
  EXPECT_EQ(j["legend"]["stops"][4]["rgb"], nlohmann::json({255, 0, 0}));
  EXPECT_TRUE(j["photometric"].is_null());
}

TEST(Report, ALabelThatIsNotUtf8IsWrittenNotThrown) {
  const nlohmann::json j = nlohmann::json::parse(MetricsJson(Result("run \xff", 0.01)));
  EXPECT_EQ(j["label"].get<std::string>(), "run \xef\xbf\xbd");
}

TEST(Report, TableInTheStudysLayout) {
  const std::vector<TableEntry> rows = {
      TableEntryOf(MetricsJson(Result("Low-cost open source stereo", 0.021)), "a"),
      TableEntryOf(MetricsJson(Result("High-end open source mono", 0.032)), "b")};
  const std::string md = TableMarkdown(rows);
  EXPECT_EQ(md.rfind("| System | Mean [m] | Std Dev [m] |", 0), 0u) << md;
  EXPECT_NE(md.find("| Low-cost open source stereo | 0.0210 | 0.0200 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| High-end open source mono | 0.0320 |"), std::string::npos) << md;
  EXPECT_NE(md.find("F@5mm | F@10mm | Scale |"), std::string::npos) << md;
  const std::string csv = TableCsv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "System,Mean [m],Std Dev [m],RMS [m],Median [m],P95 [m],Max [m],Hausdorff [m],"
            "GT->Model Mean [m],F@5mm,F@10mm,Scale");
  EXPECT_NE(csv.find("\nHigh-end open source mono,0.032,0.02,"), std::string::npos) << csv;
  EvalResult other = Result("other", 0.01);
  other.scores.pop_back();
  const std::vector<TableEntry> mixed = {rows[0], TableEntryOf(MetricsJson(other), "c")};
  EXPECT_NE(BadInputMessage([&] { TableMarkdown(mixed); }).find("thresholds"), std::string::npos);
  EXPECT_NE(BadInputMessage([&] { TableEntryOf("{\"a\": 1}", "x.json"); }).find("x.json"),
            std::string::npos);
  EXPECT_NE(BadInputMessage([&] { TableEntryOf("not json", "y.json"); }).find("y.json"),
            std::string::npos);
}

TEST(Report, VisibleFScoresBesideTheWholeMeshs) {
  EvalResult seen = Result("dense", 0.001);
  VisibleGtResult& v = seen.gt_visible.emplace();
  v.poses_path = "gt/poses.txt";
  v.cameras = 8;
  v.samples = 1000;
  v.kept = 250;
  v.gt_to_model.mean = 0.0005;
  v.scores = {{0.005, 0.1, 0.9, 0.18}, {0.01, 0.5, 1.0, 0.6667}};
  const nlohmann::json j = nlohmann::json::parse(MetricsJson(seen));
  EXPECT_EQ(j["gt_visible"]["cameras"], 8);
  EXPECT_EQ(j["gt_visible"]["min_cameras"], 2);
  EXPECT_EQ(j["gt_visible"]["gt_samples_kept"], 250);
  EXPECT_DOUBLE_EQ(j["gt_visible"]["kept_share"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["gt_visible"]["thresholds"][1]["completeness"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["thresholds"][1]["completeness"].get<double>(), 0.5);  // the whole mesh's
  EXPECT_TRUE(nlohmann::json::parse(MetricsJson(Result("x", 0.1)))["gt_visible"].is_null());
  // A row without them gets empty cells; the columns follow the whole mesh's F-scores.
  const std::vector<TableEntry> rows = {TableEntryOf(MetricsJson(seen), "a"),
                                        TableEntryOf(MetricsJson(Result("sparse", 0.02)), "b")};
  const std::string md = TableMarkdown(rows);
  EXPECT_NE(md.find("| F@5mm | F@10mm | F@5mm visible | F@10mm visible | Scale |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| 0.133 | 0.500 | 0.180 | 0.667 | 1.25000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.133 | 0.500 | - | - | 1.25000 |"), std::string::npos) << md;
  const std::string csv = TableCsv(rows);
  EXPECT_NE(csv.find(",F@5mm,F@10mm,F@5mm visible,F@10mm visible,Scale\n"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",0.1333,0.5,0.18,0.6667,1.25\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.1333,0.5,,,1.25\n"), std::string::npos) << csv;
  // Without any, the table is as before.
  EXPECT_EQ(TableMarkdown({rows[1]}).find("visible"), std::string::npos);
}

// Scale: ICP's fitted scale for a free run; with the scale held, the camera centres' similarity
// scale, which says how far off a metric model's own scale is.
TEST(Report, ScaleColumnOfHeldAndFreeRuns) {
  EvalResult held = Result("stereo", 0.01);
  held.gt_from_model.scale = 1;
  held.poses = PoseErrors{};
  held.poses->cameras = 8;
  held.poses->similarity_scale = 0.99;
  EXPECT_DOUBLE_EQ(TableEntryOf(MetricsJson(held), "a").values.back(), 0.99);
  EvalResult free = held;
  free.scale_mode = "free";
  free.gt_from_model.scale = 0.4;
  EXPECT_DOUBLE_EQ(TableEntryOf(MetricsJson(free), "b").values.back(), 0.4);
  held.poses.reset();  // no poses: the held scale, 1
  EXPECT_DOUBLE_EQ(TableEntryOf(MetricsJson(held), "c").values.back(), 1.0);
}

// A study's row that was not run has no figures: a dash in every cell (empty in the CSV) and
// the reason in a Note column, which appears only when a row has a note.
TEST(Report, TableRowWithoutFiguresSaysWhy) {
  TableEntry done = TableEntryOf(MetricsJson(Result("high-end stereo", 0.003)), "a");
  TableEntry missing;
  missing.label = "high-end OpenMVS";
  missing.note = "not run: BENTHIC_PEERS is not set, so, no";
  const std::string md = TableMarkdown({missing, done});
  EXPECT_NE(md.find("| Scale | Note |"), std::string::npos) << md;
  EXPECT_NE(md.find("| F@5mm | F@10mm |"), std::string::npos) << md;  // the measured row's
  EXPECT_NE(md.find("| high-end OpenMVS | - | - | - | - | - | - | - | - | - | - | - | not run"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| 1.25000 |  |\n"), std::string::npos) << md;
  const std::string csv = TableCsv({missing, done});
  EXPECT_NE(csv.find("high-end OpenMVS,,,,,,,,,,,,\"not run: BENTHIC_PEERS is not set, so, no\"\n"),
            std::string::npos) << csv;
  EXPECT_EQ(TableMarkdown({done}).find("Note"), std::string::npos);
}

TEST(Report, HistogramBarsHoldTheSamples) {
  std::vector<double> errors(300, 0.001);        // first bar
  errors.insert(errors.end(), 100, 0.5);         // beyond the clip
  const std::string svg = HistogramSvg(errors, 0.12, 12, "a <test>");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("a &lt;test&gt;"), std::string::npos);
  // 13 bars; the first is 75% high, the overflow bar 25%: heights in the ratio 3:1.
  const std::regex bar("<rect x=\"[0-9.]+\" y=\"[0-9.]+\" width=\"[0-9.]+\" height=\"([0-9.e+-]+)\" fill");
  std::vector<double> heights;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator(); ++it) {
    heights.push_back(std::stod((*it)[1]));
  }
  ASSERT_EQ(heights.size(), 13u);
  EXPECT_NEAR(heights.front() / heights.back(), 3.0, 1e-6);
  for (std::size_t i = 1; i + 1 < heights.size(); ++i) EXPECT_EQ(heights[i], 0);
  EXPECT_NE(svg.find("n = 400"), std::string::npos);
}

// The bar heights of a histogram's SVG, first to overflow.
std::vector<double> BarHeights(const std::string& svg) {
  const std::regex bar("<rect x=\"[0-9.e+-]+\" y=\"[0-9.e+-]+\" width=\"[0-9.e+-]+\" height=\"([0-9.e+-]+)\" fill");
  std::vector<double> heights;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator(); ++it) {
    heights.push_back(std::stod((*it)[1]));
  }
  return heights;
}

// Errors a billion times the clip (a tiny --clip, a far point) once overflowed the bar index
// and crashed: they belong in the overflow bar.
TEST(Report, HistogramOfErrorsFarBeyondTheClip) {
  for (const double clip : {1e-10, 1e-9, 0.05}) {
    SCOPED_TRACE(clip);
    const std::vector<double> errors = {0.0, 0.002, 0.3, 1e9, 1e300,
                                        std::numeric_limits<double>::infinity()};
    const std::vector<double> heights = BarHeights(HistogramSvg(errors, clip, 50, "far"));
    ASSERT_EQ(heights.size(), 51u);
    EXPECT_GT(heights.front(), 0);
    EXPECT_GT(heights.back(), 0);
  }
}

TEST(Report, HistogramPercentIsEachBinsShare) {
  const std::vector<double> errors = {0.0, 0.01, 0.011, 0.05, 0.2, std::nan("")};
  const std::vector<double> percent = HistogramPercent(errors, 0.06, 6);  // 1 cm bins
  ASSERT_EQ(percent.size(), 7u);
  EXPECT_DOUBLE_EQ(percent[0], 100.0 / 6);
  EXPECT_DOUBLE_EQ(percent[1], 200.0 / 6);
  EXPECT_DOUBLE_EQ(percent[5], 100.0 / 6);
  EXPECT_DOUBLE_EQ(percent[6], 200.0 / 6);  // 0.2 and NaN: at or above the clip
  EXPECT_EQ(percent[2] + percent[3] + percent[4], 0);
}

TEST(Report, HistogramsOfSeveralRunsShareOnePlot) {
  const HistogramSeries a{"stereo", HistogramPercent({0.001, 0.002}, 0.12, 12)};
  const HistogramSeries b{"mono <free scale>", HistogramPercent({0.05, 0.5}, 0.12, 12)};
  const std::string svg = HistogramsSvg({a, b}, 0.12, "two runs");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  std::size_t lines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 2u);
  EXPECT_NE(svg.find(">stereo</text>"), std::string::npos);
  EXPECT_NE(svg.find("mono &lt;free scale&gt;"), std::string::npos);
  // b's overflow share (50 %) is drawn, a's (0 %) has no height.
  const std::vector<double> heights = BarHeights(svg);
  ASSERT_EQ(heights.size(), 2u);
  EXPECT_EQ(heights[0], 0);
  EXPECT_GT(heights[1], 0);
  const HistogramSeries other_bins{"other", HistogramPercent({0.001}, 0.12, 10)};
  EXPECT_NE(BadInputMessage([&] { HistogramsSvg({a, other_bins}, 0.12, "x"); }).find("other"),
            std::string::npos);
  EXPECT_NE(BadInputMessage([&] { HistogramsSvg({}, 0.12, "x"); }).find("at least one"),
            std::string::npos);
}

TEST(Report, ErrorColourOfAnyError) {
  const Eigen::Vector3f red(1, 0, 0), blue(0, 0, 1);
  EXPECT_EQ(ErrorColour(1e9, 1e-10), red);
  EXPECT_EQ(ErrorColour(std::numeric_limits<double>::infinity(), 0.05), red);
  EXPECT_EQ(ErrorColour(std::nan(""), 0.05), red);  // never a crash; callers grey out NaN
  EXPECT_EQ(ErrorColour(0, 1e-10), blue);
  EXPECT_EQ(ErrorColour(-1, 0.05), blue);
}

TEST(Report, HeatmapOfACloudWithAFarPoint) {
  Model m;
  for (int i = 0; i < 20; ++i) m.vertices.emplace_back(0.01 * i, 0.02 * i, 0);
  m.vertices.emplace_back(1e9, 0, 0);
  std::vector<double> errors(m.vertices.size(), 0.001);
  errors.back() = 1e9;
  const Raster r = RenderHeatmap(m, errors, 1e-10, 200);
  EXPECT_EQ(r.width, 200 + 130);
  EXPECT_EQ(r.rgb.size(), 3u * r.width * r.height);
}

TEST(Report, HeatmapColoursTheSurfaceFromAbove) {
  Model m = MakeGrid(10, 1.0, [](double, double) { return 0.0; });
  std::vector<double> errors(m.vertices.size());
  for (std::size_t i = 0; i < errors.size(); ++i) errors[i] = m.vertices[i].x() < 0.5 ? 0 : 0.12;
  Model two_layers = m;  // a second, higher sheet over the left half hides the first
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    two_layers.vertices.push_back(m.vertices[i] * 0.4 + Eigen::Vector3d(0, 0, 1));
    errors.push_back(0.06);
  }
  for (const auto& f : m.faces) two_layers.faces.push_back(f.array() + static_cast<int>(m.vertices.size()));
  const Raster r = RenderHeatmap(two_layers, errors, 0.12, 200);
  EXPECT_EQ(r.width, 200 + 130);
  EXPECT_EQ(r.height, 240);
  const auto pixel = [&](int x, int y) {
    const std::uint8_t* p = &r.rgb[3 * (y * r.width + x)];
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  const int top = (240 - 200) / 2;
  const Eigen::Vector3i right = pixel(180, top + 100), hidden = pixel(40, top + 180),
                        left = pixel(40, top + 60);
  EXPECT_GT(right.x(), 100);  // red (error at the clip), shaded
  EXPECT_EQ(right.y() + right.z(), 0);
  EXPECT_GT(hidden.y(), 100);  // green: the upper sheet (0.06 m)
  EXPECT_EQ(hidden.x() + hidden.z(), 0);
  EXPECT_GT(left.z(), 100);  // blue: the lower sheet where it is visible
  EXPECT_EQ(left.x() + left.y(), 0);
  EXPECT_EQ(pixel(205, 5), Eigen::Vector3i(255, 255, 255));  // background
}

// --heatmap-view gt: the map spans the given footprint, so that a model covering half of it
// fills half the map and leaves the rest white.
TEST(Report, HeatmapOverAFootprintLargerThanTheModel) {
  const Model m = MakeGrid(10, 0.5, [](double, double) { return 0.0; });  // x, y in [0, 0.5]
  const std::vector<double> errors(m.vertices.size(), 0.0);
  const Eigen::AlignedBox2d footprint(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0.5));
  const Raster r = RenderHeatmap(m, errors, 0.12, 200, footprint);
  EXPECT_EQ(r.width, 200 + 130);
  const auto pixel = [&](int x, int y) {
    const std::uint8_t* p = &r.rgb[3 * (y * r.width + x)];
    return Eigen::Vector3i(p[0], p[1], p[2]);
  };
  const int middle = r.height / 2;
  EXPECT_GT(pixel(50, middle).z(), 100);  // blue: the model, over the footprint's left half
  EXPECT_EQ(pixel(150, middle), Eigen::Vector3i(255, 255, 255));  // the right half is empty
  // A model larger than the footprint stays in the map: the gap before the colour bar is white.
  const Eigen::AlignedBox2d small(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.25, 0.25));
  const Raster clipped = RenderHeatmap(m, errors, 0.12, 200, small);
  for (int y = 0; y < clipped.height; ++y) {
    const std::uint8_t* p = &clipped.rgb[3 * (static_cast<std::size_t>(y) * clipped.width + 205)];
    ASSERT_EQ(Eigen::Vector3i(p[0], p[1], p[2]), Eigen::Vector3i(255, 255, 255)) << y;
  }
  // Without a footprint the model fills the map.
  const Raster own = RenderHeatmap(m, errors, 0.12, 200);
  EXPECT_GT(own.rgb[3 * (static_cast<std::size_t>(own.height / 2) * own.width + 150) + 2], 100);
}

TEST(Report, ErrorsPlyIsTheModelColouredByError) {
  ScratchDir dir;
  Model m = MakeGrid(1, 1.0, [](double, double) { return 0.0; });
  WriteErrorsPly(dir / "e.ply", m, {0, 0.06, 0.2, std::nan("")}, 0.12);
  const TriangleMesh e = ReadMeshPly(dir / "e.ply");
  ASSERT_TRUE(e.HasColour());
  EXPECT_EQ(e.faces, m.faces);
  EXPECT_EQ(e.colours[0], Eigen::Vector3f(0, 0, 1));
  EXPECT_EQ(e.colours[1], Eigen::Vector3f(0, 1, 0));
  EXPECT_EQ(e.colours[2], Eigen::Vector3f(1, 0, 0));
  EXPECT_NEAR(e.colours[3].x(), 128 / 255.f, 1e-6);
  EXPECT_NE(ReadTextFile(dir / "e.ply").find("red >= 0.12 m"), std::string::npos);
}

}  // namespace
}  // namespace benthic
