// ICP against exact answers: a known rigid transform, a known similarity, no overlap.
#include <gtest/gtest.h>

#include "benthic/eval/icp.h"
#include "benthic/eval/sampling.h"
#include "eval/shapes.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

double RelativeError(const Sim3d& estimate, const Sim3d& truth) {
  return (estimate.Matrix() - truth.Matrix()).norm() / truth.Matrix().norm();
}

// The model is the ground truth moved by model_from_gt; ICP must find its inverse.
IcpResult Recover(const Sim3d& gt_from_model, bool free_scale, const Model& gt,
                  std::size_t samples_count = 20000) {
  const Model model = Moved(gt, gt_from_model.Inverse());
  const SurfaceSamples samples = SampleSurface(model, samples_count, 9);
  IcpOptions options;
  options.free_scale = free_scale;
  return RefineAlignment(TriangleSurface(gt), samples.points, Sim3d(), options);
}

TEST(Icp, RecoversAKnownRigidTransform) {
  const Model gt = MakeTerrain();
  const Sim3d truth = MakeSim(1, {0.3, -0.5, 1}, 4, {0.021, -0.013, 0.017});
  const IcpResult r = Recover(truth, false, gt);
  EXPECT_TRUE(r.converged) << r.iterations;
  EXPECT_LT(RelativeError(r.gt_from_model, truth), 1e-5);
  EXPECT_LT((r.gt_from_model.translation - truth.translation).norm(), 1e-5 * truth.translation.norm());
  EXPECT_LT(Eigen::AngleAxisd(r.gt_from_model.rotation * truth.rotation.transpose()).angle(),
            1e-5 * 4 * M_PI / 180);
  EXPECT_DOUBLE_EQ(r.gt_from_model.scale, 1);
  EXPECT_LT(r.rms_residual, 1e-7);
  std::printf("rigid: relative matrix error %.3g after %d iterations\n",
              RelativeError(r.gt_from_model, truth), r.iterations);
}

TEST(Icp, RecoversAKnownSimilarityWithFreeScale) {
  const Model gt = MakeTerrain();
  const Sim3d truth = MakeSim(1.06, {1, 0.2, 0.4}, 3, {-0.015, 0.02, 0.01});
  const IcpResult r = Recover(truth, true, gt);
  EXPECT_TRUE(r.converged) << r.iterations;
  EXPECT_NEAR(r.gt_from_model.scale, truth.scale, 1e-4);
  EXPECT_LT(RelativeError(r.gt_from_model, truth), 1e-5);
  std::printf("similarity: scale error %.3g, relative matrix error %.3g after %d iterations\n",
              std::abs(r.gt_from_model.scale - truth.scale), RelativeError(r.gt_from_model, truth),
              r.iterations);
}

TEST(Icp, FixedScaleLeavesAScaledModelScaled) {
  const Model gt = MakeTerrain(40);
  const IcpResult r = Recover(MakeSim(1.05, {0, 0, 1}, 0, {0, 0, 0}), false, gt, 2000);
  EXPECT_DOUBLE_EQ(r.gt_from_model.scale, 1);
  EXPECT_GT(r.rms_residual, 1e-4);  // what a wrong scale leaves behind
}

TEST(Icp, RobustToOutliers) {
  const Model gt = MakeTerrain();
  const Sim3d truth = MakeSim(1, {0, 1, 1}, 2, {0.01, 0.0, -0.01});
  const Model model = Moved(gt, truth.Inverse());
  std::vector<Eigen::Vector3d> points = SampleSurface(model, 10000, 2).points;
  for (std::size_t i = 0; i < points.size(); i += 10) points[i].z() += 0.03;  // 10% off by 3 cm
  IcpOptions options;
  const IcpResult r = RefineAlignment(TriangleSurface(gt), points, Sim3d(), options);
  EXPECT_LT((r.gt_from_model.translation - truth.translation).norm(), 1e-3);
}

TEST(Icp, NoOverlapIsBadInput) {
  const Model gt = MakeTerrain(30);
  const Model far = Moved(gt, MakeSim(1, {0, 0, 1}, 0, {5, 0, 0}));
  const std::string message = BadInputMessage([&] {
    RefineAlignment(TriangleSurface(gt), far.vertices, Sim3d(), IcpOptions());
  });
  EXPECT_NE(message.find("no overlap after alignment"), std::string::npos) << message;
}

}  // namespace
}  // namespace benthic
