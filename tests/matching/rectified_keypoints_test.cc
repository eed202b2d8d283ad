#include "benthic/matching/rectified_keypoints.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/synthetic_rig.h"

namespace benthic {
namespace {

using testing::PointsInView;
using testing::TestRig;

TEST(RectifiedKeypoints, ArePixelsRectifiedWithTheKeypointsShapes) {
  const StereoGeometry g(TestRig());
  Keypoints six;  // x y a11 a12 a21 a22: scale 2 at angle 0, scale 3 at angle pi/2
  six.rows = 2;
  six.cols = 6;
  six.data = {100.5f, 200.25f, 2, 0, 0, 2, 300, 150, 0, -3, 3, 0};
  Keypoints four;  // x y scale orientation
  four.rows = 1;
  four.cols = 4;
  four.data = {420, 310, 5.5f, -1.25f};
  Keypoints two;
  two.rows = 1;
  two.cols = 2;
  two.data = {420, 310};
  const auto left = RectifyLeftKeypoints(g, six), right = RectifyRightKeypoints(g, six);
  ASSERT_EQ(left.size(), 2u);
  ASSERT_EQ(right.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d p(six.data[6 * i], six.data[6 * i + 1]);
    EXPECT_EQ(left[i].row, g.RectifyLeft(p).row);
    EXPECT_EQ(left[i].column, g.RectifyLeft(p).column);
    EXPECT_EQ(right[i].row, g.RectifyRight(p).row);
    EXPECT_EQ(right[i].column, g.RectifyRight(p).column);
  }
  EXPECT_FLOAT_EQ(left[0].scale, 2);
  EXPECT_FLOAT_EQ(left[0].angle, 0);
  EXPECT_FLOAT_EQ(left[1].scale, 3);
  EXPECT_FLOAT_EQ(right[1].angle, static_cast<float>(M_PI / 2));
  EXPECT_EQ(RectifyLeftKeypoints(g, four)[0].scale, 5.5f);
  EXPECT_EQ(RectifyLeftKeypoints(g, four)[0].angle, -1.25f);
  EXPECT_EQ(RectifyLeftKeypoints(g, two)[0].scale, 0);
  EXPECT_EQ(RectifyLeftKeypoints(g, two)[0].row, RectifyLeftKeypoints(g, four)[0].row);
}

TEST(StereoPairGeometry, HoldsForCorrespondences) {
  StereoRig rig = TestRig();
  for (Camera* c : {&rig.left, &rig.right}) {
    for (int i = 4; i < 8; ++i) c->params[i] = 0;  // F is exact for undistorted pixels
  }
  const StereoGeometry g(rig);
  const TwoViewGeometryRow geometry = StereoPairGeometry(g, {});
  EXPECT_EQ(geometry.config, TwoViewConfig::kCalibrated);
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> F(geometry.F.data()), E(geometry.E.data());
  for (const auto& p : PointsInView(rig, 50, 0.5, 3.0, 3)) {
    const Eigen::Vector3d q = rig.right_from_left * p;
    const Eigen::Vector2d l = ImageFromCamera(rig.left, p), r = ImageFromCamera(rig.right, q);
    EXPECT_NEAR(r.homogeneous().dot(F * l.homogeneous()), 0, 1e-9);
    EXPECT_NEAR((q / q.z()).dot(E * (p / p.z())), 0, 1e-12);
  }
  EXPECT_NEAR(Eigen::Vector3d(geometry.tvec[0], geometry.tvec[1], geometry.tvec[2]).norm(), 0.12004, 1e-4);
}

}  // namespace
}  // namespace benthic
