// benthic's multi-view PatchMatch against exact synthetic views of textured planes
// (plane_scene.h): completeness, depth and normal accuracy on a fronto-parallel plane, a slanted
// plane and a two-plane step; the geometric pass; determinism across thread counts; bad input.
#include "benthic/mvs/patchmatch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstring>
#include <functional>

#include "benthic/core/error.h"
#include "benthic/core/threads.h"
#include "plane_scene.h"

namespace benthic {
namespace {

using testing::PlaneScene;
using testing::ScenePlane;

struct Score {
  double completeness = 0;        // share of the counted pixels with a depth
  double median_error = 0;        // relative depth error
  double median_normal_deg = 0;   // angle to the true normal
  double within_1pct = 0;         // share of the pixels with a depth within 1 %
  int counted = 0;
};

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Over the pixels `border` or more from the image's edge, with a true depth, that `keep` accepts.
Score Evaluate(const DepthMap& map, const PlaneScene& scene, int border,
               const std::function<bool(int, int)>& keep = [](int, int) { return true; }) {
  Score s;
  std::vector<double> errors, angles;
  int within = 0;
  for (int y = border; y < map.height - border; ++y) {
    for (int x = border; x < map.width - border; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      const testing::TruePixel& t = scene.truth[i];
      if (std::isnan(t.depth) || !keep(x, y)) continue;
      ++s.counted;
      if (std::isnan(map.depth[i])) continue;
      const double e = std::abs(map.depth[i] - t.depth) / t.depth;
      errors.push_back(e);
      within += e <= 0.01;
      const Eigen::Vector3d n(map.normals[3 * i], map.normals[3 * i + 1], map.normals[3 * i + 2]);
      angles.push_back(std::acos(std::clamp(n.normalized().dot(t.normal), -1.0, 1.0)) * 180 / M_PI);
    }
  }
  s.completeness = static_cast<double>(errors.size()) / std::max(1, s.counted);
  s.median_error = Median(errors);
  s.median_normal_deg = Median(angles);
  s.within_1pct = static_cast<double>(within) / std::max<std::size_t>(1, errors.size());
  return s;
}

void Print(const char* what, const Score& s) {
  std::printf("%s: completeness %.4f, median error %.5f %%, median normal error %.2f deg, "
              "within 1 %% %.4f\n",
              what, s.completeness, 100 * s.median_error, s.median_normal_deg, s.within_1pct);
}

std::vector<ScenePlane> FrontalPlane() { return {{{0, 0, 2}, {0, 0, -1}}}; }

std::vector<ScenePlane> SlantedPlane() {  // 35 degrees about the x axis
  const double a = 35 * M_PI / 180;
  return {{{0, 0, 2}, {0, std::sin(a), -std::cos(a)}}};
}

std::vector<ScenePlane> Step() {  // a near plane left of x = -0.1, a far one behind
  return {{{0, 0, 1.6}, {0, 0, -1}, true, -0.1}, {{0, 0, 2.2}, {0, 0, -1}}};
}

PlaneScene SmallScene(std::vector<ScenePlane> planes) {
  return PlaneScene(std::move(planes), 96, 72, 80, 4, 0.3, 2, 60);
}

constexpr int kBorder = 8;

TEST(PatchMatch, FrontalPlaneIsCompleteAndAccurate) {
  const PlaneScene scene = SmallScene(FrontalPlane());
  const DepthMap map = EstimatePatchMatch(scene.problem, PatchMatchOptions());
  const Score s = Evaluate(map, scene, kBorder);
  Print("frontal", s);
  EXPECT_GE(s.completeness, 0.9);
  EXPECT_LE(s.median_error, 0.002);
  EXPECT_LE(s.median_normal_deg, 3);
  EXPECT_GE(s.within_1pct, 0.95);
}

TEST(PatchMatch, SlantedPlaneIsCompleteAndAccurate) {
  const PlaneScene scene = SmallScene(SlantedPlane());
  const DepthMap map = EstimatePatchMatch(scene.problem, PatchMatchOptions());
  const Score s = Evaluate(map, scene, kBorder);
  Print("slanted", s);
  EXPECT_GE(s.completeness, 0.9);
  EXPECT_LE(s.median_error, 0.002);
  EXPECT_LE(s.median_normal_deg, 3);
  EXPECT_GE(s.within_1pct, 0.95);
}

TEST(PatchMatch, StepKeepsBothPlanesAwayFromTheEdge) {
  const PlaneScene scene = SmallScene(Step());
  const DepthMap map = EstimatePatchMatch(scene.problem, PatchMatchOptions());
  // The edge's column in the reference: x = -0.1 m on the near plane at 1.6 m.
  const double edge = scene.views[0].camera.Cx() + 80 * (-0.1 / 1.6) - 0.5;
  const auto away = [&](int x, int) { return std::abs(x - edge) > 4; };
  const Score s = Evaluate(map, scene, kBorder, away);
  Print("step", s);
  EXPECT_GE(s.completeness, 0.9);
  EXPECT_LE(s.median_error, 0.002);
  EXPECT_LE(s.median_normal_deg, 3);
  EXPECT_GE(s.within_1pct, 0.95);
  for (const bool near : {true, false}) {  // each side on its own
    const auto side = [&](int x, int y) { return away(x, y) && ((x < edge) == near); };
    const Score part = Evaluate(map, scene, kBorder, side);
    EXPECT_GE(part.completeness, 0.85) << (near ? "near" : "far");
    EXPECT_LE(part.median_error, 0.002) << (near ? "near" : "far");
  }
}

TEST(PatchMatch, NoiseAndExposureDifferencesAreTolerated) {
  PlaneScene scene = SmallScene(SlantedPlane());
  scene.Degrade(0.01, 5);  // gains 0.85 to 1.3, offsets of +-0.025, noise of 1 %
  const DepthMap map = EstimatePatchMatch(scene.problem, PatchMatchOptions());
  const Score s = Evaluate(map, scene, kBorder);
  Print("noisy", s);
  EXPECT_GE(s.completeness, 0.9);
  EXPECT_LE(s.median_error, 0.002);
  EXPECT_LE(s.median_normal_deg, 5);
  EXPECT_GE(s.within_1pct, 0.9);
}

TEST(PatchMatch, OutputIsWellFormed) {
  PlaneScene scene = SmallScene(SlantedPlane());
  scene.views[0].name = "left/0001.png";
  scene.views[0].image_id = ImageId(5);
  const DepthMap map = EstimatePatchMatch(scene.problem, PatchMatchOptions());
  EXPECT_EQ(map.width, 96);
  EXPECT_EQ(map.height, 72);
  EXPECT_EQ(map.image_name, "left/0001.png");
  EXPECT_EQ(map.image_id, ImageId(5));
  EXPECT_EQ(map.depth_min, scene.problem.depth_min);
  EXPECT_EQ(map.depth_max, scene.problem.depth_max);
  ASSERT_TRUE(map.HasNormals() && map.HasConfidence());
  const Camera& c = scene.views[0].camera;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      const Eigen::Vector3d n(map.normals[3 * i], map.normals[3 * i + 1], map.normals[3 * i + 2]);
      const float confidence = map.confidence[i];
      if (std::isnan(map.depth[i])) {
        EXPECT_TRUE(n.array().isNaN().all());
        EXPECT_EQ(confidence, 0);
        continue;
      }
      EXPECT_GE(map.depth[i], map.depth_min);
      EXPECT_LE(map.depth[i], map.depth_max);
      EXPECT_NEAR(n.norm(), 1, 1e-5);
      const Eigen::Vector3d ray((x + 0.5 - c.Cx()) / c.Fx(), (y + 0.5 - c.Cy()) / c.Fy(), 1);
      EXPECT_LT(n.dot(ray), 0) << "the normal faces away from the camera at " << x << ", " << y;
      EXPECT_GE(confidence, 1 - PatchMatchOptions().max_cost - 1e-6);
      EXPECT_LE(confidence, 1);
    }
  }
}

// The photometric maps of every view of the scene, each with all the others as sources.
std::vector<DepthMap> AllPhotometric(PlaneScene& scene, const PatchMatchOptions& o) {
  std::vector<DepthMap> maps;
  for (std::size_t v = 0; v < scene.views.size(); ++v) {
    scene.Wire(static_cast<int>(v));
    maps.push_back(EstimatePatchMatch(scene.problem, o));
  }
  scene.Wire(0);
  return maps;
}

TEST(PatchMatch, GeometricPassKeepsAccuracyAndRemovesOutliers) {
  PlaneScene scene = SmallScene(SlantedPlane());
  const PatchMatchOptions o;
  std::vector<DepthMap> maps = AllPhotometric(scene, o);
  const std::vector<const DepthMap*> sources = {&maps[1], &maps[2], &maps[3], &maps[4]};
  const Score before = Evaluate(maps[0], scene, kBorder);
  const DepthMap clean = RefineGeometric(scene.problem, maps[0], sources, o);
  const Score after = Evaluate(clean, scene, kBorder);
  Print("photometric", before);
  Print("geometric", after);
  EXPECT_GE(after.completeness, before.completeness - 0.01);
  EXPECT_LE(after.median_error, std::max(0.002, 1.1 * before.median_error));
  EXPECT_LE(after.median_normal_deg, 3);

  // A 24 x 20 block of the reference's photometric map 12 % too far, facing the camera.
  DepthMap corrupted = maps[0];
  const auto in_block = [](int x, int y) { return x >= 30 && x < 54 && y >= 24 && y < 44; };
  for (int y = 0; y < corrupted.height; ++y) {
    for (int x = 0; x < corrupted.width; ++x) {
      if (!in_block(x, y)) continue;
      const std::size_t i = static_cast<std::size_t>(y) * corrupted.width + x;
      corrupted.depth[i] = static_cast<float>(1.12 * scene.truth[i].depth);
      corrupted.normals[3 * i] = corrupted.normals[3 * i + 1] = 0;
      corrupted.normals[3 * i + 2] = -1;
    }
  }
  const Score injected = Evaluate(corrupted, scene, kBorder, in_block);
  EXPECT_LT(injected.within_1pct, 0.01);
  const DepthMap repaired = RefineGeometric(scene.problem, corrupted, sources, o);
  const Score fixed = Evaluate(repaired, scene, kBorder, in_block);
  Print("outlier block after the geometric pass", fixed);
  EXPECT_GE(fixed.within_1pct, 0.99);
  EXPECT_GE(fixed.completeness, 0.9);
  EXPECT_LE(fixed.median_error, 0.002);

  // The same block wrong in one source's map: that view pays the reprojection error there, and
  // the best three views are the others.
  DepthMap wrong_source = maps[1];
  for (int y = 24; y < 44; ++y) {
    for (int x = 30; x < 54; ++x) wrong_source.depth[static_cast<std::size_t>(y) * 96 + x] *= 1.12f;
  }
  const std::vector<const DepthMap*> one_wrong = {&wrong_source, &maps[2], &maps[3], &maps[4]};
  const Score unharmed = Evaluate(RefineGeometric(scene.problem, maps[0], one_wrong, o), scene, kBorder);
  Print("geometric, one source map with a wrong block", unharmed);
  EXPECT_GE(unharmed.completeness, before.completeness - 0.01);
  EXPECT_LE(unharmed.median_error, std::max(0.002, 1.1 * before.median_error));
  EXPECT_GE(unharmed.within_1pct, 0.99);
}

TEST(PatchMatch, GeometricPassUsesTheSourcesWithMaps) {
  PlaneScene scene = SmallScene(FrontalPlane());
  const PatchMatchOptions o;
  std::vector<DepthMap> maps = AllPhotometric(scene, o);
  // Source 2 has no map: its view pays the truncated error, so the best three are the others.
  const std::vector<const DepthMap*> sources = {&maps[1], nullptr, &maps[3], &maps[4]};
  const Score s = Evaluate(RefineGeometric(scene.problem, maps[0], sources, o), scene, kBorder);
  Print("geometric, one source map missing", s);
  EXPECT_GE(s.completeness, 0.9);
  EXPECT_LE(s.median_error, 0.002);
  // Without any map every view pays it: the combined cost rises by geometric_weight *
  // geometric_max_error = 0.9, above max_cost, and nothing is kept.
  const std::vector<const DepthMap*> none(4, nullptr);
  EXPECT_EQ(Evaluate(RefineGeometric(scene.problem, maps[0], none, o), scene, kBorder).completeness, 0);
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(PatchMatch, SameResultWithOneAndTwoThreads) {
  PlaneScene scene = SmallScene(Step());
  PatchMatchOptions o;
  o.seed = 11;
  DepthMap one, two;
  {
    const ThreadLimit limit(1);
    one = EstimatePatchMatch(scene.problem, o);
  }
  {
    const ThreadLimit limit(2);
    two = EstimatePatchMatch(scene.problem, o);
  }
  EXPECT_TRUE(SameBits(one.depth, two.depth));
  EXPECT_TRUE(SameBits(one.normals, two.normals));
  EXPECT_TRUE(SameBits(one.confidence, two.confidence));
  o.seed = 12;
  const DepthMap other = EstimatePatchMatch(scene.problem, o);
  EXPECT_FALSE(SameBits(one.depth, other.depth)) << "the seed changes nothing";
}

TEST(PatchMatch, MalformedProblemsAreInternalErrors) {
  PlaneScene scene = SmallScene(FrontalPlane());
  const PatchMatchOptions o;
  PatchMatchProblem p = scene.problem;
  p.sources.clear();
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  p = scene.problem;
  p.sources[2] = p.reference;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  p = scene.problem;
  p.reference = nullptr;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  p = scene.problem;
  p.depth_min = p.depth_max;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  p.depth_min = 0;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  p.depth_min = NAN;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);

  MvsView wrong = scene.views[2];
  wrong.grey.resize(wrong.grey.size() - 1);
  p = scene.problem;
  p.sources[1] = &wrong;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  wrong = scene.views[2];
  wrong.width = 95;  // the camera says 96
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  wrong = scene.views[2];
  wrong.grey[100] = 1.5f;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  wrong.grey[100] = NAN;
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);
  wrong = scene.views[2];
  wrong.camera.model = CameraModel::kOpenCv;
  wrong.camera.params.resize(8, 0);
  EXPECT_THROW(EstimatePatchMatch(p, o), InternalError);

  const DepthMap photometric = EstimatePatchMatch(scene.problem, o);
  const std::vector<const DepthMap*> three(3, nullptr);
  EXPECT_THROW(RefineGeometric(scene.problem, photometric, three, o), InternalError);
  DepthMap small = photometric;
  small.width = 48;
  const std::vector<const DepthMap*> four = {nullptr, &small, nullptr, nullptr};
  EXPECT_THROW(RefineGeometric(scene.problem, photometric, four, o), InternalError);
  const std::vector<const DepthMap*> none(4, nullptr);
  EXPECT_THROW(RefineGeometric(scene.problem, small, none, o), InternalError);
}

void ExpectBadOption(const PatchMatchOptions& o, const std::string& name) {
  try {
    o.Check();
    ADD_FAILURE() << "no BadInput for " << name;
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(PatchMatch, BadOptionsAreBadInputNamingTheOption) {
  EXPECT_NO_THROW(PatchMatchOptions().Check());
  PatchMatchOptions o;
  o.window_radius = 0;
  ExpectBadOption(o, "--pm-window-radius");
  o = {};
  o.window_radius = 11;
  ExpectBadOption(o, "--pm-window-radius");
  o = {};
  o.window_step = 6;
  ExpectBadOption(o, "--pm-window-step");
  o = {};
  o.sigma_colour = NAN;
  ExpectBadOption(o, "--pm-sigma-colour");
  o = {};
  o.max_incidence_deg = 90;
  ExpectBadOption(o, "--pm-max-incidence");
  o = {};
  o.levels = 0;
  ExpectBadOption(o, "--pm-levels");
  PlaneScene scene = SmallScene(FrontalPlane());
  o = {};
  o.top_views = 0;
  EXPECT_THROW(EstimatePatchMatch(scene.problem, o), BadInput);

  OptionRegistry registry;
  o = {};
  o.Register(registry);
  for (const OptionSpec& spec : registry.Options()) {
    EXPECT_EQ(spec.name.rfind("pm-", 0), 0u) << spec.name;
    EXPECT_FALSE(spec.help.empty()) << spec.name;
  }
}

// Not a test: the speed figure of docs/mvs-patchmatch.md. Run with
//   build/tests/test_mvs_patchmatch --gtest_also_run_disabled_tests --gtest_filter='*Speed*'
TEST(PatchMatch, DISABLED_Speed) {
  const PlaneScene scene(SlantedPlane(), 340, 256, 280, 4, 0.3, 2, 400);
  const PatchMatchOptions o;
  const ThreadLimit limit(1);
  DepthMap map;
  double seconds = 1e9;  // the best of three runs' processor time
  for (int run = 0; run < 3; ++run) {
    const std::clock_t start = std::clock();
    map = EstimatePatchMatch(scene.problem, o);
    seconds = std::min(seconds, static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
  }
  const double megapixels = 340 * 256 / 1e6;
  std::printf("340 x 256, 4 sources, one thread: %.3f s, %.0f ms per megapixel per source\n",
              seconds, 1000 * seconds / megapixels / 4);
  Print("speed scene", Evaluate(map, scene, 16));
}

}  // namespace
}  // namespace benthic
