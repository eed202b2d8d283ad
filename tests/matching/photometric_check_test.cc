#include "benthic/matching/photometric_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

namespace benthic {
namespace {

// A parallel pinhole rig (rectification is the identity) and a textured left image whose right
// image is the same texture moved 7 px to the left: every true match has disparity 7.
struct Scene {
  StereoRig rig;
  GreyImage8 left, right;
};

Scene MakeScene() {
  Scene s;
  Camera c;
  c.model = CameraModel::kPinhole;
  c.width = 200;
  c.height = 120;
  c.params = {500, 500, 100, 60};
  s.rig.left = s.rig.right = c;
  s.rig.right_from_left = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-0.1, 0, 0));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::array<double, 4>> blobs;
  for (int i = 0; i < 400; ++i) blobs.push_back({u(rng) * 220, u(rng) * 120, 1.5 + 3 * u(rng), u(rng) - 0.5});
  const auto texture = [&](double x, double y) {
    double v = 0.5;
    for (const auto& b : blobs) {
      v += b[3] * std::exp(-((x - b[0]) * (x - b[0]) + (y - b[1]) * (y - b[1])) / (2 * b[2] * b[2]));
    }
    return static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255 + 0.5);
  };
  for (GreyImage8* image : {&s.left, &s.right}) {
    image->width = 200;
    image->height = 120;
    image->pixels.resize(200 * 120);
  }
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 200; ++x) {
      s.left.pixels[y * 200 + x] = texture(x, y);
      s.right.pixels[y * 200 + x] = texture(x + 7, y);
    }
  }
  return s;
}

TEST(PhotometricCheck, KeepsTrueDisparitiesAndDropsOffByMoreThanHalfAPixel) {
  const Scene s = MakeScene();
  const StereoGeometry g(s.rig);
  std::vector<RectifiedPoint> left, right;
  FeatureMatches matches;
  // Pairs of keypoints: (left x, right x, expected to pass).
  const std::vector<std::tuple<double, double, bool>> cases = {
      {50.5, 43.5, true}, {80.5, 73.5, true}, {120.5, 113.3, true},  // 0.2 px off: within
      {60.5, 52.0, false},                                            // 1.5 px off
      {100.5, 94.5, false},                                           // 1 px off
  };
  for (const auto& [xl, xr, pass] : cases) {
    left.push_back(g.RectifyLeft(Eigen::Vector2d(xl, 60.5)));
    right.push_back(g.RectifyRight(Eigen::Vector2d(xr, 60.5)));
    matches.emplace_back(static_cast<std::uint32_t>(left.size() - 1),
                         static_cast<std::uint32_t>(right.size() - 1));
  }
  const FeatureMatches kept = CheckPhotometric(g, s.left, s.right, left, right, RowOffset{}, matches,
                                               PhotometricCheck{});
  std::vector<bool> passed(cases.size(), false);
  for (const auto& [i, j] : kept) passed[i] = true;
  for (std::size_t k = 0; k < cases.size(); ++k) EXPECT_EQ(passed[k], std::get<2>(cases[k])) << k;
}

TEST(PhotometricCheck, FlatPatchesCannotBeConfirmed) {
  Scene s = MakeScene();
  std::fill(s.left.pixels.begin(), s.left.pixels.end(), 128);
  std::fill(s.right.pixels.begin(), s.right.pixels.end(), 128);
  const StereoGeometry g(s.rig);
  const std::vector<RectifiedPoint> left{g.RectifyLeft(Eigen::Vector2d(50.5, 60.5))};
  const std::vector<RectifiedPoint> right{g.RectifyRight(Eigen::Vector2d(43.5, 60.5))};
  EXPECT_TRUE(CheckPhotometric(g, s.left, s.right, left, right, RowOffset{}, {{0, 0}},
                               PhotometricCheck{}).empty());
}

TEST(PhotometricCheck, UnrectifyInvertsRectify) {
  const StereoRig rig = [] {
    StereoRig r;
    Camera c;
    c.model = CameraModel::kOpenCv;
    c.width = 640;
    c.height = 480;
    c.params = {600, 601, 320.5, 240.5, -0.05, 0.01, 0.0005, -0.0003};
    r.left = r.right = c;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
    r.right_from_left = Rigid3d(q, -(q * Eigen::Vector3d(0.12, 0.003, -0.002)));
    return r;
  }();
  const StereoGeometry g(rig);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(10.5, 20.5), Eigen::Vector2d(320, 240),
                                  Eigen::Vector2d(630.2, 470.7)}) {
    const RectifiedPoint a = g.RectifyLeft(p), b = g.RectifyRight(p);
    EXPECT_LT((g.LeftPixel(a.row, a.column) - p).norm(), 1e-3);  // float rectified positions
    EXPECT_LT((g.RightPixel(b.row, b.column) - p).norm(), 1e-3);
  }
}

}  // namespace
}  // namespace benthic
