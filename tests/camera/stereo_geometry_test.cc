#include "benthic/camera/stereo_geometry.h"

#include <gtest/gtest.h>

#include "testing/synthetic_rig.h"

namespace benthic {
namespace {

using testing::PointsInView;
using testing::TestRig;

void ExpectRowsAgreeAndDepthsTriangulate(const StereoRig& rig) {
  const StereoGeometry g(rig);
  EXPECT_NEAR(g.BaselineM(), 0.12004, 1e-4);
  for (const auto& p : PointsInView(rig, 200, 0.5, 4.0, 1)) {
    const Eigen::Vector2d l = ImageFromCamera(rig.left, p);
    const Eigen::Vector2d r = ImageFromCamera(rig.right, rig.right_from_left * p);
    const RectifiedPoint a = g.RectifyLeft(l), b = g.RectifyRight(r);
    EXPECT_NEAR(a.row, b.row, 2e-3);  // float storage of ~500 px values
    const double disparity = a.column - b.column;
    ASSERT_GT(disparity, 0);
    // Depth along the rectified axis: the point's distance along a direction within a few
    // degrees of the left optical axis.
    EXPECT_NEAR(g.DepthFromDisparity(disparity), p.z(), 0.03 * p.z());
    EXPECT_LT((g.Triangulate(l, r) - p).norm(), 1e-9 * p.norm());
  }
}

TEST(StereoGeometry, HorizontalRig) { ExpectRowsAgreeAndDepthsTriangulate(TestRig(false)); }
TEST(StereoGeometry, VerticalRig) { ExpectRowsAgreeAndDepthsTriangulate(TestRig(true)); }

TEST(StereoGeometry, DepthIsExactForAParallelRig) {
  StereoRig rig = TestRig();
  rig.right = rig.left;
  rig.right_from_left = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-0.1, 0, 0));
  const StereoGeometry g(rig);
  for (const auto& p : PointsInView(rig, 50, 0.5, 3.0, 2)) {
    const RectifiedPoint a = g.RectifyLeft(ImageFromCamera(rig.left, p));
    const RectifiedPoint b = g.RectifyRight(ImageFromCamera(rig.right, rig.right_from_left * p));
    EXPECT_NEAR(g.DepthFromDisparity(a.column - b.column), p.z(), 1e-4 * p.z());
  }
}

// A left ray's rectified position is its pixel's, and the disparity of a point with its
// rectified depth gives back its left-camera depth exactly (what dense stereo relies on).
void ExpectRaysGiveLeftDepths(const StereoRig& rig) {
  const StereoGeometry g(rig);
  for (const auto& p : PointsInView(rig, 100, 0.5, 4.0, 3)) {
    double rectified_z = 0;
    const RectifiedPoint a = g.RectifyLeftRay(p, &rectified_z);
    const RectifiedPoint b = g.RectifyLeft(ImageFromCamera(rig.left, p));
    EXPECT_NEAR(a.row, b.row, 1e-3);
    EXPECT_NEAR(a.column, b.column, 1e-3);
    const RectifiedPoint r = g.RectifyRight(ImageFromCamera(rig.right, rig.right_from_left * p));
    const double rectified_depth = g.DepthFromDisparity(a.column - r.column);
    EXPECT_NEAR(rectified_depth / rectified_z, p.z(), 1e-4 * p.z());
  }
}

TEST(StereoGeometry, LeftRaysGiveLeftDepthsHorizontal) { ExpectRaysGiveLeftDepths(TestRig(false)); }
TEST(StereoGeometry, LeftRaysGiveLeftDepthsVertical) { ExpectRaysGiveLeftDepths(TestRig(true)); }

}  // namespace
}  // namespace benthic
