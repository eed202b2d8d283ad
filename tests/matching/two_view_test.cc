#include "benthic/matching/two_view.h"

#include <gtest/gtest.h>

#include <set>

#include "testing/synthetic_rig.h"

namespace benthic {
namespace {

using namespace testing;

TEST(TwoView, FindsTheTrueInliersAndPose) {
  // Two views of a survey: the second camera moved 0.3 m sideways and turned a little.
  StereoRig views = TestRig();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.1, 1, -0.3).normalized()));
  views.right_from_left = Rigid3d(q, -(q * Eigen::Vector3d(0.3, 0.05, 0.02)));
  const auto points = PointsInView(views, 200, 1.5, 3.0, 8);
  Keypoints ka, kb;
  for (const auto& p : points) {
    AppendKeypoint(ka, ImageFromCamera(views.left, p));
    AppendKeypoint(kb, ImageFromCamera(views.right, views.right_from_left * p));
  }
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(0, 640), y(0, 480);
  for (int i = 0; i < 80; ++i) {  // outliers: unrelated pixels
    AppendKeypoint(ka, {x(rng), y(rng)});
    AppendKeypoint(kb, {x(rng), y(rng)});
  }
  FeatureMatches matches;
  for (int i = 0; i < ka.rows; ++i) matches.emplace_back(i, i);
  const TwoViewGeometryRow g =
      VerifyCalibrated(views.left, KeypointRays(views.left, ka), views.right,
                       KeypointRays(views.right, kb), matches, VerifyOptions{});
  ASSERT_EQ(g.config, TwoViewConfig::kCalibrated);
  std::set<std::uint32_t> inliers;
  for (const auto& [i, j] : g.inliers) inliers.insert(i);
  for (std::uint32_t i = 0; i < points.size(); ++i) EXPECT_TRUE(inliers.count(i)) << i;
  EXPECT_LE(inliers.size(), points.size() + 4);  // a random pair can lie on its epipolar line
  const Eigen::Quaterniond found(g.qvec[0], g.qvec[1], g.qvec[2], g.qvec[3]);
  EXPECT_LT(found.angularDistance(q), 1e-5);
  const Eigen::Vector3d t = views.right_from_left.translation.normalized();
  EXPECT_LT((Eigen::Vector3d(g.tvec[0], g.tvec[1], g.tvec[2]) - t).norm(), 1e-4);
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> E(g.E.data());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = points[i], r = views.right_from_left * p;
    EXPECT_NEAR((r / r.norm()).dot(E * (p / p.norm())) / E.norm(), 0, 1e-6);
  }
}

TEST(TwoView, TooFewMatchesAreDegenerate) {
  const StereoRig views = TestRig();
  Keypoints k;
  for (int i = 0; i < 10; ++i) AppendKeypoint(k, {10.0 * i, 5.0 * i});
  FeatureMatches matches;
  for (int i = 0; i < 10; ++i) matches.emplace_back(i, i);
  const auto rays = KeypointRays(views.left, k);
  const TwoViewGeometryRow g = VerifyCalibrated(views.left, rays, views.left, rays, matches, VerifyOptions{});
  EXPECT_EQ(g.config, TwoViewConfig::kDegenerate);
  EXPECT_TRUE(g.inliers.empty());
}

}  // namespace
}  // namespace benthic
