// Which ground-truth points the survey's cameras see, against footprints and shadows worked out
// by hand: two pinhole cameras over a plane with a small square above it, a distorted camera
// whose polynomial folds a far point back into the image, and the stereo survey's cameras.
#include "benthic/eval/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

namespace benthic {
namespace {

// A camera at `centre` looking straight down (-z): x_cam = y_world, y_cam = x_world.
Rigid3d LookingDownFrom(const Eigen::Vector3d& centre) {
  Eigen::Matrix3d cam_from_world;
  cam_from_world << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Quaterniond q(cam_from_world);
  return {q, -(q * centre)};
}

// fx = fy = 100, principal point at the image centre (COLMAP's convention), width x height.
Camera Pinhole(int width, int height, const std::vector<double>& distortion = {}) {
  Eigen::Matrix3d K;
  K << 100, 0, width / 2.0 - kColmapPixelOffset, 0, 100, height / 2.0 - kColmapPixelOffset, 0, 0,
      1;
  return CameraFromOpenCv(K, distortion, width, height);
}

// The plane z = 0 (4 x 4 m) and a square 0.1 m a side at z = 0.5 above the origin.
TriangleMesh PlaneWithSquare() {
  TriangleMesh m;
  m.vertices = {{-2, -2, 0},         {2, -2, 0},         {2, 2, 0},         {-2, 2, 0},
                {-0.05, -0.05, 0.5}, {0.05, -0.05, 0.5}, {0.05, 0.05, 0.5}, {-0.05, 0.05, 0.5}};
  m.faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  return m;
}

bool Inside(double v, double lo, double hi) { return v > lo && v < hi; }

TEST(Visibility, TwoCamerasOverAPlaneSeeTheirCommonFootprintOutsideTheShadows) {
  // 100 x 60 px at f = 100 from 1 m up: |y| < 0.5 and |x - centre x| < 0.3 on the plane.
  // Camera A at (0, 0, 1), B at (0.2, 0, 1): both see x in (-0.1, 0.3), |y| < 0.5. The square
  // (half the way down) hides twice its size: x, y in (-0.1, 0.1) from A, and
  // x in (-0.3, -0.1), |y| < 0.1 from B.
  const TriangleMesh mesh = PlaneWithSquare();
  const Camera camera = Pinhole(100, 60);
  const std::vector<SurveyCamera> cameras = {{camera, LookingDownFrom({0, 0, 1})},
                                             {camera, LookingDownFrom({0.2, 0, 1})}};
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < 120; ++j) {
    for (int i = 0; i < 100; ++i) {  // 3 mm off every boundary (they are at multiples of 0.05)
      points.emplace_back(-0.597 + 0.01 * i, -0.597 + 0.01 * j, 0);
    }
  }
  const std::vector<bool> seen = SeenByCameras(mesh, cameras, points);
  ASSERT_EQ(seen.size(), points.size());
  int kept = 0, shadowed = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k].x(), y = points[k].y();
    const bool both = Inside(x, -0.1, 0.3) && Inside(y, -0.5, 0.5);
    const bool shadow_a = Inside(x, -0.1, 0.1) && Inside(y, -0.1, 0.1);
    const bool shadow_b = Inside(x, -0.3, -0.1) && Inside(y, -0.1, 0.1);
    EXPECT_EQ(seen[k], both && !shadow_a && !shadow_b) << x << " " << y;
    kept += seen[k];
    shadowed += both && shadow_a;
  }
  EXPECT_EQ(kept, 40 * 100 - 20 * 20);  // the common footprint less A's shadow in it
  EXPECT_EQ(shadowed, 20 * 20);
  // One camera is enough when asked: A sees a corner of its footprint and the square's top, not
  // the plane under the square nor beyond its footprint. B does not see that part of the
  // square's top (at 0.5 m it sees x in (0.05, 0.35)), but sees under the square's corner.
  VisibilityOptions one;
  one.min_cameras = 1;
  const std::vector<Eigen::Vector3d> probes = {
      {0.25, 0.45, 0}, {0.01, 0.02, 0.5}, {0.05, 0.05, 0}, {0.35, 0, 0}};
  EXPECT_EQ(SeenByCameras(mesh, {cameras[0]}, probes, one),
            std::vector<bool>({true, true, false, false}));
  EXPECT_EQ(SeenByCameras(mesh, {cameras[1]}, probes, one),
            std::vector<bool>({true, false, true, true}));
  EXPECT_EQ(SeenByCameras(mesh, {cameras[0]}, probes), std::vector<bool>(4, false));
}

TEST(Visibility, APointBehindTheCameraOrFoldedInByTheDistortionIsNotSeen) {
  // k1 = -0.5: the distorted radius r (1 - r^2 / 2) peaks at 0.544 (r = 0.816) and comes back
  // to the image's middle beyond; the image (60 x 60 px, f = 100) reaches 0.42 at its corners.
  const Camera camera = Pinhole(60, 60, {-0.5, 0, 0, 0, 0});
  const Rigid3d pose = LookingDownFrom({0, 0, 1});
  const Eigen::Vector3d folded(0, 1.5, 0);  // x_cam / z = 1.5: distorted to -0.19, 11 px in
  const Eigen::Vector2d pixel = ImageFromCamera(camera, pose * folded);
  ASSERT_TRUE(pixel.x() > 0 && pixel.x() < 60 && pixel.y() > 0 && pixel.y() < 60) << pixel;
  TriangleMesh mesh = PlaneWithSquare();
  mesh.faces.resize(2);  // the plane alone
  VisibilityOptions one;
  one.min_cameras = 1;
  const std::vector<bool> seen =
      SeenByCameras(mesh, {{camera, pose}}, {folded, {0.1, 0.1, 0}, {0.1, 0.1, 2}}, one);
  EXPECT_EQ(seen, std::vector<bool>({false, true, false}));  // the last is above the camera
}

TEST(Visibility, TheSurveysCamerasAreEveryFramesLeftAndRight) {
  StereoRig rig;
  rig.left = Pinhole(100, 60);
  rig.right = Pinhole(80, 40);
  rig.right_from_left.translation = {-0.1, 0, 0};
  const std::map<int, Rigid3d> poses = {{0, LookingDownFrom({0, 0, 1})},
                                        {1, LookingDownFrom({0.5, 0, 1})}};
  const std::vector<SurveyCamera> cameras = StereoSurveyCameras(poses, rig);
  ASSERT_EQ(cameras.size(), 4u);
  EXPECT_EQ(cameras[1].camera.width, 80);
  EXPECT_EQ(cameras[2].camera.width, 100);
  // The right camera of frame 1 sits 0.1 m along the left camera's x (world y).
  const Eigen::Vector3d centre = cameras[3].cam_from_world.Inverse().translation;
  EXPECT_NEAR((centre - Eigen::Vector3d(0.5, 0.1, 1)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace benthic
