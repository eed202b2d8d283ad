// The stereo engine, the multi-view check and fusion on exact inputs: a textured plane seen by
// a distorted stereo pair, whose depth at every pixel is known.
#include "benthic/mvs/stereo_engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <vector>

#include "benthic/mvs/depth_accuracy.h"
#include "benthic/mvs/depth_filter.h"
#include "benthic/mvs/fusion.h"

namespace benthic {
namespace {

constexpr int kW = 320, kH = 240;
constexpr double kPlaneZ = 1.5;  // the plane z = 1.5 m in world (= first left camera) coordinates

Camera DistortedCamera() {
  Camera c;
  c.model = CameraModel::kOpenCv;
  c.width = kW;
  c.height = kH;
  c.params = {300, 300, 160.5, 120.5, -0.05, 0.01, 0.0005, -0.0003};
  return c;
}

// A band-limited texture on the plane: sums of sinusoids of periods 15 to 59 mm (3 to 12 pixels:
// point sampling does not alias it).
float Texture(double x, double y) {
  double v = 0;
  for (int k = 0; k < 12; ++k) {
    const double f = 2 * M_PI / (0.015 + 0.004 * k), a = 0.7 * k + 0.3;
    v += std::sin(f * (std::cos(a) * x + std::sin(a) * y) + k);
  }
  return static_cast<float>(0.5 + 0.04 * v);
}

// The view's image of the plane (its pixels' rays met with z = kPlaneZ), and the true depths.
RgbImage Render(const DenseView& v, DepthMap* truth) {
  RgbImage image{kW, kH, std::vector<float>(3 * kW * kH)};
  if (truth) *truth = {kW, kH, std::vector<float>(kW * kH)};
  const Rigid3d world_from_cam = v.cam_from_world.Inverse();
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const Eigen::Vector3d ray = world_from_cam.rotation * CameraRayFromImage(v.source_camera, {x + 0.5, y + 0.5});
      const Eigen::Vector3d c = world_from_cam.translation;
      const double t = (kPlaneZ - c.z()) / ray.z();
      const Eigen::Vector3d p = c + t * ray;
      const float g = Texture(p.x(), p.y());
      for (int k = 0; k < 3; ++k) image.pixels[3 * (y * kW + x) + k] = g;
      if (truth) truth->depth[y * kW + x] = static_cast<float>((v.cam_from_world * p).z());
    }
  }
  return image;
}

DenseView View(double x, int partner, bool left) {
  DenseView v;
  v.source_camera = DistortedCamera();
  v.camera = PinholeOf(v.source_camera);
  v.cam_from_world = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * x, Eigen::Vector3d::UnitY())),
                             Eigen::Vector3d(-x, 0.001, 0));
  v.partner = partner;
  v.left = left;
  v.name = "view" + std::to_string(static_cast<int>(x * 1000));
  return v;
}

TEST(StereoEngine, RecoversAPlaneFromADistortedPair) {
  const DenseView left = View(0, 1, true), right = View(0.1, 0, false);
  DepthMap truth;
  const RgbImage l = Render(left, &truth), r = Render(right, nullptr);
  const DepthMap map = StereoDepthMap({&left, &right, &l, &r, {1.0, 2.2, true}}, StereoOptions{});
  ASSERT_EQ(map.width, kW);
  ASSERT_TRUE(map.HasNormals() && map.HasConfidence());
  const DepthAccuracy a = CompareWithTrueDepth(map, left.camera, truth, left.source_camera, 8);
  // The right image sees the plane's left 20 columns (the disparity) not at all.
  EXPECT_GT(a.completeness, 0.85) << a.completeness;
  EXPECT_LT(a.median_relative, 0.0008) << a.median_relative;  // measured 0.055 %
  EXPECT_GT(a.within_1_percent, 0.99) << a.within_1_percent;
  // Normals: the plane's (0, 0, -1) seen from the camera, within a few degrees.
  std::vector<double> angles;
  for (std::size_t k = 0; k < map.depth.size(); ++k) {
    if (!std::isfinite(map.normals[3 * k])) continue;
    const Eigen::Vector3d n(map.normals[3 * k], map.normals[3 * k + 1], map.normals[3 * k + 2]);
    angles.push_back(std::acos(std::clamp(-n.z(), -1.0, 1.0)) * 180 / M_PI);
  }
  ASSERT_FALSE(angles.empty());
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  EXPECT_LT(angles[angles.size() / 2], 3.0);
}

TEST(DepthFilter, RemovesWhatTheNeighboursSeeThrough) {
  const DenseView a = View(0, -1, true), b = View(0.05, -1, true);
  DepthMap ma, mb;
  Render(a, &ma);
  Render(b, &mb);
  // A floating blob 20 cm in front of the plane in a's map only.
  for (int y = 100; y < 120; ++y) {
    for (int x = 150; x < 170; ++x) ma.depth[y * kW + x] = 1.3f;
  }
  DepthFilterOptions o;
  const DepthFilterCounts counts = FilterDepthMap(ma, a, {{&b, &mb}}, o);
  EXPECT_EQ(counts.contradicted, 400u);
  for (int y = 100; y < 120; ++y) EXPECT_TRUE(std::isnan(ma.depth[y * kW + 160]));
  EXPECT_TRUE(std::isfinite(ma.depth[50 * kW + 160]));  // the plane around it stays
  EXPECT_GT(counts.after, counts.before - 400 - 5000);  // the strip b does not see stays (keep_unseen)
  // With min_consistent 1 and keep_unseen false, only what b sees stays.
  DepthMap again;
  Render(a, &again);
  o.keep_unseen = false;
  const DepthFilterCounts strict = FilterDepthMap(again, a, {{&b, &mb}}, o);
  EXPECT_GT(strict.unsupported, 0u);
  EXPECT_EQ(strict.contradicted, 0u);
}

// A depth that falls in a neighbour's image where that neighbour found no depth (a faint
// floor) is unsupported, not unseen: keep_unseen keeps only what falls in no neighbour's image.
TEST(DepthFilter, AHoleInTheNeighbourIsNoLicence) {
  const DenseView a = View(0, -1, true), b = View(0.05, -1, true);
  DepthMap ma, mb;
  Render(a, &ma);
  Render(b, &mb);
  for (float& d : mb.depth) d = std::numeric_limits<float>::quiet_NaN();  // b matched nothing
  const std::size_t valid = static_cast<std::size_t>(
      std::count_if(ma.depth.begin(), ma.depth.end(), [](float d) { return std::isfinite(d); }));
  const DepthFilterCounts counts = FilterDepthMap(ma, a, {{&b, &mb}}, DepthFilterOptions{});
  EXPECT_GT(counts.unsupported, valid / 2);  // all but the strip outside b's image
  EXPECT_TRUE(std::isnan(ma.depth[50 * kW + 160]));
  EXPECT_GT(counts.after, 0u);  // the strip b does not see at all stays
  EXPECT_LT(counts.after, valid / 4);
}

TEST(Fusion, MergesTheViewsOfOnePlanePoint) {
  std::vector<DenseView> views = {View(0, -1, true), View(0.05, -1, true)};
  std::vector<std::shared_ptr<LoadedView>> loaded;
  for (const DenseView& v : views) {
    auto l = std::make_shared<LoadedView>();
    l->image = Render(v, &l->map);
    // Exact maps in the undistorted camera: the plane's depth along each pinhole ray.
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const Eigen::Vector3d ray = CameraRayFromImage(v.camera, {x + 0.5, y + 0.5});
        const Rigid3d wc = v.cam_from_world.Inverse();
        const Eigen::Vector3d d = wc.rotation * ray;
        const double t = (kPlaneZ - wc.translation.z()) / d.z();
        l->map.depth[y * kW + x] = static_cast<float>(t);  // ray has z = 1: t is the depth
        const Eigen::Vector3d n = v.cam_from_world.rotation * Eigen::Vector3d(0, 0, -1);
        l->map.normals.resize(3 * kW * kH);
        for (int k = 0; k < 3; ++k) l->map.normals[3 * (y * kW + x) + k] = static_cast<float>(n[k]);
      }
    }
    loaded.push_back(l);
  }
  const std::vector<FusionView> order = {{0, {1}, {0}}, {1, {0}, {1}}};
  FusionSummary summary;
  const PointCloud cloud = FuseDepthMaps(
      views, order, [&](int v) { return std::shared_ptr<const LoadedView>(loaded[v]); },
      FusionOptions{}, NoProgress(), &summary);
  ASSERT_GT(cloud.size(), 40000u);
  std::size_t both = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_NEAR(cloud.positions[i].z(), kPlaneZ, 1e-4);
    EXPECT_NEAR(cloud.scales[i], cloud.positions[i].z() / 300, 0.02 * kPlaneZ / 300);
    EXPECT_EQ(cloud.Views(i).size(), 2u);  // min_views 2: every kept point is seen by both
    both += cloud.Views(i).size() == 2;
  }
  // Points only one view sees are dropped; each point of the overlap takes about one pixel of
  // each view.
  EXPECT_EQ(both, cloud.size());
  EXPECT_GT(summary.dropped, 0u);
  EXPECT_LT(cloud.size(), static_cast<std::size_t>(kW * kH));
}

}  // namespace
}  // namespace benthic
