// The bundle adjustment residuals: the projection equals camera.h's, and Ceres' automatic
// derivatives agree with finite differences.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "benthic/sfm/cost_functions.h"

namespace benthic {
namespace {

Camera FullCamera() {
  Camera c;
  c.camera_id = CameraId(1);
  c.model = CameraModel::kFullOpenCv;
  c.width = 1360;
  c.height = 1024;
  c.params = {1400, 1398, 680.5, 512.5, -0.12, 0.05, 0.001, -0.0007, 0.01, 0.002, -0.001, 0.0005};
  return c;
}

TEST(CostFunctions, ProjectionIsCameraHs) {
  for (const Camera& camera : {FullCamera(), [] {
         Camera c = FullCamera();
         c.model = CameraModel::kOpenCv;
         c.params.resize(8);
         return c;
       }()}) {
    const auto k = IntrinsicsBlock(camera);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, -0.2, 1.5), Eigen::Vector3d(-0.4, 0.3, 1.1)}) {
      const Eigen::Vector2d expected = ImageFromCamera(camera, p);
      EXPECT_LT((ProjectWithIntrinsics(k.data(), Eigen::Vector3d(p)) - expected).norm(), 1e-9);
    }
  }
}

TEST(CostFunctions, RigResidualDerivativesMatchFiniteDifferences) {
  const Camera camera = FullCamera();
  auto k = IntrinsicsBlock(camera);
  Eigen::Quaterniond sensor_q(Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.1, 1, 0.2).normalized()));
  Eigen::Vector3d sensor_t(-0.25, 0.003, 0.002);
  Eigen::Quaterniond rig_q(Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, 0.1, 0.05).normalized()));
  Eigen::Vector3d rig_t(0.4, -0.2, 1.6);
  Eigen::Vector3d point(0.3, 0.1, 0.05);
  // The residual at the true projection is zero; the check is on its derivatives.
  const Eigen::Vector3d in_camera = sensor_q * (rig_q * point + rig_t) + sensor_t;
  const Eigen::Vector2d observed = ImageFromCamera(camera, in_camera) + Eigen::Vector2d(0.3, -0.2);
  ceres::AutoDiffCostFunction<RigReprojection, 2, kIntrinsicsSize, 4, 3, 4, 3, 3> cost(
      new RigReprojection(observed));
  std::vector<double*> blocks{k.data(), sensor_q.coeffs().data(), sensor_t.data(),
                              rig_q.coeffs().data(), rig_t.data(), point.data()};
  const std::vector<int> sizes{kIntrinsicsSize, 4, 3, 4, 3, 3};
  std::vector<std::vector<double>> jacobians(6);
  std::vector<double*> jacobian_ptrs;
  for (int b = 0; b < 6; ++b) {
    jacobians[b].resize(2 * sizes[b]);
    jacobian_ptrs.push_back(jacobians[b].data());
  }
  double residual[2];
  ASSERT_TRUE(cost.Evaluate(blocks.data(), residual, jacobian_ptrs.data()));
  EXPECT_NEAR(residual[0], -0.3, 1e-9);  // projected - observed
  EXPECT_NEAR(residual[1], 0.2, 1e-9);
  // Central differences of the functor, block by block, in the blocks' own coordinates (the
  // quaternions' four numbers: what Ceres's quaternion manifold then maps to its tangent).
  const RigReprojection functor(observed);
  const auto evaluate = [&](double* r) {
    functor(blocks[0], blocks[1], blocks[2], blocks[3], blocks[4], blocks[5], r);
  };
  for (int b = 0; b < 6; ++b) {
    for (int i = 0; i < sizes[b]; ++i) {
      double& x = blocks[b][i];
      const double original = x, h = 1e-6 * std::max(1.0, std::abs(x));
      double plus[2], minus[2];
      x = original + h;
      evaluate(plus);
      x = original - h;
      evaluate(minus);
      x = original;
      for (int r = 0; r < 2; ++r) {
        const double numeric = (plus[r] - minus[r]) / (2 * h);
        const double automatic = jacobians[b][r * sizes[b] + i];
        EXPECT_NEAR(automatic, numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
            << "block " << b << " parameter " << i << " residual " << r;
      }
    }
  }
}

TEST(CostFunctions, LeftResidualIsTheRigResidualWithIdentitySensor) {
  const Camera camera = FullCamera();
  auto k = IntrinsicsBlock(camera);
  Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rig_q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  Eigen::Vector3d rig_t(0.1, 0.2, 1.5), point(0.05, -0.1, 0.2);
  const Eigen::Vector2d observed(700, 500);
  double a[2], b[2];
  Reprojection{observed}(k.data(), rig_q.coeffs().data(), rig_t.data(), point.data(), a);
  RigReprojection{observed}(k.data(), identity.coeffs().data(), zero.data(), rig_q.coeffs().data(),
                            rig_t.data(), point.data(), b);
  EXPECT_DOUBLE_EQ(a[0], b[0]);
  EXPECT_DOUBLE_EQ(a[1], b[1]);
}

// A cost function's residual and Jacobians (row-major, one per block) at `blocks`.
struct Evaluation {
  double residual[2];
  std::vector<std::vector<double>> jacobians;
};
Evaluation Evaluate(const ceres::CostFunction& cost, const std::vector<double*>& blocks) {
  Evaluation e;
  std::vector<double*> pointers;
  for (const int size : cost.parameter_block_sizes()) {
    e.jacobians.emplace_back(2 * size);
    pointers.push_back(e.jacobians.back().data());
  }
  EXPECT_TRUE(cost.Evaluate(blocks.data(), e.residual, pointers.data()));
  return e;
}

// The residual with some leading blocks as constants equals the full rig residual, and its
// Jacobians are the full one's for the remaining blocks.
void ExpectSameAsRigResidual(const Evaluation& full, const Evaluation& part) {
  EXPECT_NEAR(full.residual[0], part.residual[0], 1e-9);
  EXPECT_NEAR(full.residual[1], part.residual[1], 1e-9);
  const std::size_t skipped = full.jacobians.size() - part.jacobians.size();
  for (std::size_t b = 0; b < part.jacobians.size(); ++b) {
    const std::vector<double>& expected = full.jacobians[b + skipped];
    ASSERT_EQ(part.jacobians[b].size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_NEAR(part.jacobians[b][i], expected[i], 1e-9 * std::max(1.0, std::abs(expected[i])))
          << "block " << b << " entry " << i;
    }
  }
}

class HeldBlocks : public ::testing::Test {
 protected:
  std::array<double, kIntrinsicsSize> k = IntrinsicsBlock(FullCamera());
  Eigen::Quaterniond sensor_q{Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.1, 1, 0.2).normalized())};
  Eigen::Vector3d sensor_t{-0.25, 0.003, 0.002};
  Eigen::Quaterniond rig_q{Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, 0.1, 0.05).normalized())};
  Eigen::Vector3d rig_t{0.4, -0.2, 1.6}, point{0.3, 0.1, 0.05};
  Eigen::Vector2d observed{650, 480};

  Evaluation Full() {
    const ceres::AutoDiffCostFunction<RigReprojection, 2, kIntrinsicsSize, 4, 3, 4, 3, 3> full(
        new RigReprojection(observed));
    return Evaluate(full, {k.data(), sensor_q.coeffs().data(), sensor_t.data(),
                           rig_q.coeffs().data(), rig_t.data(), point.data()});
  }
};

TEST_F(HeldBlocks, FixedCameraResidualIsTheRigResidualWithConstants) {
  const ceres::AutoDiffCostFunction<FixedCameraReprojection, 2, 4, 3, 3> fixed(
      new FixedCameraReprojection(k, sensor_q, sensor_t, observed));
  ExpectSameAsRigResidual(Full(),
                          Evaluate(fixed, {rig_q.coeffs().data(), rig_t.data(), point.data()}));
}

TEST_F(HeldBlocks, FixedIntrinsicsResidualIsTheRigResidualWithConstantIntrinsics) {
  const ceres::AutoDiffCostFunction<FixedIntrinsicsRigReprojection, 2, 4, 3, 4, 3, 3> fixed(
      new FixedIntrinsicsRigReprojection(k, observed));
  ExpectSameAsRigResidual(Full(), Evaluate(fixed, {sensor_q.coeffs().data(), sensor_t.data(),
                                                   rig_q.coeffs().data(), rig_t.data(),
                                                   point.data()}));
}

// A self-calibrated camera's residual is the rig residual with the intrinsics rebuilt from its
// free parameters (fy = f * fy / fx); its derivative by f is the full one's by fx plus fy / fx
// times that by fy, by cx, cy, k1, k2, p1, p2 the full one's.
TEST_F(HeldBlocks, SelfCalibratedResidualIsTheRigResidual) {
  std::array<double, kSelfCalibrationSize> free = SelfCalibrationBlock(k);
  const ceres::AutoDiffCostFunction<SelfCalibratedRigReprojection, 2, kSelfCalibrationSize, 4, 3,
                                    4, 3, 3>
      rig(new SelfCalibratedRigReprojection(k, observed));
  const Evaluation full = Full();
  const Evaluation self = Evaluate(rig, {free.data(), sensor_q.coeffs().data(), sensor_t.data(),
                                         rig_q.coeffs().data(), rig_t.data(), point.data()});
  EXPECT_NEAR(self.residual[0], full.residual[0], 1e-9);
  EXPECT_NEAR(self.residual[1], full.residual[1], 1e-9);
  for (std::size_t b = 1; b < full.jacobians.size(); ++b) {
    for (std::size_t i = 0; i < full.jacobians[b].size(); ++i) {
      EXPECT_NEAR(self.jacobians[b][i], full.jacobians[b][i], 1e-9 * std::max(1.0, std::abs(full.jacobians[b][i])));
    }
  }
  const double aspect = k[1] / k[0];
  for (int r = 0; r < 2; ++r) {
    const double* j = full.jacobians[0].data() + r * kIntrinsicsSize;
    const double* s = self.jacobians[0].data() + r * kSelfCalibrationSize;
    EXPECT_NEAR(s[kFocal], j[0] + aspect * j[1], 1e-9);
    EXPECT_NEAR(s[kCx], j[2], 1e-9);
    EXPECT_NEAR(s[kCy], j[3], 1e-9);
    EXPECT_NEAR(s[kK1], j[4], 1e-9 * std::max(1.0, std::abs(j[4])));
    EXPECT_NEAR(s[kK2], j[5], 1e-9 * std::max(1.0, std::abs(j[5])));
    EXPECT_NEAR(s[kP1], j[6], 1e-9 * std::max(1.0, std::abs(j[6])));
    EXPECT_NEAR(s[kP2], j[7], 1e-9 * std::max(1.0, std::abs(j[7])));
  }
  // With the sensor held, the same residual and derivatives for the free block.
  const ceres::AutoDiffCostFunction<SelfCalibratedReprojection, 2, kSelfCalibrationSize, 4, 3, 3>
      held(new SelfCalibratedReprojection(k, sensor_q, sensor_t, observed));
  const Evaluation h =
      Evaluate(held, {free.data(), rig_q.coeffs().data(), rig_t.data(), point.data()});
  EXPECT_NEAR(h.residual[0], full.residual[0], 1e-9);
  for (int i = 0; i < 2 * kSelfCalibrationSize; ++i) {
    EXPECT_NEAR(h.jacobians[0][i], self.jacobians[0][i], 1e-9 * std::max(1.0, std::abs(self.jacobians[0][i])));
  }
  // And the block round-trips.
  std::array<double, kIntrinsicsSize> back = k;
  back[0] = back[1] = 1;
  back[1] = aspect;
  SetFromSelfCalibrationBlock(free, back);
  for (int i = 0; i < kIntrinsicsSize; ++i) EXPECT_NEAR(back[i], k[i], 1e-12 * std::abs(k[i]));
}

// A weight multiplies the residual and every Jacobian entry, in each of the rig residuals.
TEST_F(HeldBlocks, WeightScalesTheResidualAndItsJacobians) {
  constexpr double w = 0.125;
  const auto expect_scaled = [&](const Evaluation& plain, const Evaluation& weighted) {
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(weighted.residual[i], w * plain.residual[i], 1e-12);
    ASSERT_EQ(plain.jacobians.size(), weighted.jacobians.size());
    for (std::size_t b = 0; b < plain.jacobians.size(); ++b) {
      for (std::size_t i = 0; i < plain.jacobians[b].size(); ++i) {
        EXPECT_NEAR(weighted.jacobians[b][i], w * plain.jacobians[b][i],
                    1e-12 * std::max(1.0, std::abs(plain.jacobians[b][i])));
      }
    }
  };
  const std::vector<double*> all{k.data(), sensor_q.coeffs().data(), sensor_t.data(),
                                 rig_q.coeffs().data(), rig_t.data(), point.data()};
  const ceres::AutoDiffCostFunction<RigReprojection, 2, kIntrinsicsSize, 4, 3, 4, 3, 3> rig(
      new RigReprojection(observed, w));
  expect_scaled(Full(), Evaluate(rig, all));
  const std::vector<double*> left{k.data(), rig_q.coeffs().data(), rig_t.data(), point.data()};
  const ceres::AutoDiffCostFunction<Reprojection, 2, kIntrinsicsSize, 4, 3, 3> plain_left(
      new Reprojection(observed));
  const ceres::AutoDiffCostFunction<Reprojection, 2, kIntrinsicsSize, 4, 3, 3> weighted_left(
      new Reprojection(observed, w));
  expect_scaled(Evaluate(plain_left, left), Evaluate(weighted_left, left));
  const std::vector<double*> pose_point{rig_q.coeffs().data(), rig_t.data(), point.data()};
  const ceres::AutoDiffCostFunction<FixedCameraReprojection, 2, 4, 3, 3> plain_fixed(
      new FixedCameraReprojection(k, sensor_q, sensor_t, observed));
  const ceres::AutoDiffCostFunction<FixedCameraReprojection, 2, 4, 3, 3> weighted_fixed(
      new FixedCameraReprojection(k, sensor_q, sensor_t, observed, w));
  expect_scaled(Evaluate(plain_fixed, pose_point), Evaluate(weighted_fixed, pose_point));
  const std::vector<double*> rig_blocks{sensor_q.coeffs().data(), sensor_t.data(),
                                        rig_q.coeffs().data(), rig_t.data(), point.data()};
  const ceres::AutoDiffCostFunction<FixedIntrinsicsRigReprojection, 2, 4, 3, 4, 3, 3> plain_rig(
      new FixedIntrinsicsRigReprojection(k, observed));
  const ceres::AutoDiffCostFunction<FixedIntrinsicsRigReprojection, 2, 4, 3, 4, 3, 3> weighted_rig(
      new FixedIntrinsicsRigReprojection(k, observed, w));
  expect_scaled(Evaluate(plain_rig, rig_blocks), Evaluate(weighted_rig, rig_blocks));
}

}  // namespace
}  // namespace benthic
