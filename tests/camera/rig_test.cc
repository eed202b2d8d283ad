#include "benthic/camera/rig.h"

#include <gtest/gtest.h>

#include <random>

namespace benthic {
namespace {

class RandomTransforms : public ::testing::Test {
 protected:
  Rigid3d RandomRigid() {
    Eigen::Quaterniond q(Normal(), Normal(), Normal(), Normal());
    q.normalize();
    return {q, RandomVector() * 5.0};
  }
  Eigen::Vector3d RandomVector() { return {Normal(), Normal(), Normal()}; }
  double Normal() { return normal_(rng_); }

 private:
  std::mt19937 rng_{20240611};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

TEST_F(RandomTransforms, ApplyIsRotateThenTranslate) {
  for (int i = 0; i < 50; ++i) {
    const Rigid3d b_from_a = RandomRigid();
    const Eigen::Vector3d x = RandomVector();
    const Eigen::Vector3d expected =
        b_from_a.rotation.toRotationMatrix() * x + b_from_a.translation;
    EXPECT_LT((b_from_a * x - expected).norm(), 1e-12);
  }
}

TEST_F(RandomTransforms, InverseUndoes) {
  for (int i = 0; i < 100; ++i) {
    const Rigid3d b_from_a = RandomRigid();
    const Eigen::Vector3d x = RandomVector();
    EXPECT_LT((b_from_a.Inverse() * (b_from_a * x) - x).norm(), 1e-12);
    EXPECT_LT((b_from_a * (b_from_a.Inverse() * x) - x).norm(), 1e-12);
    const Rigid3d identity = b_from_a.Inverse() * b_from_a;
    EXPECT_LT(identity.rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
    EXPECT_LT(identity.translation.norm(), 1e-12);
  }
}

TEST_F(RandomTransforms, CompositionAppliesRightFirst) {
  for (int i = 0; i < 100; ++i) {
    const Rigid3d b_from_a = RandomRigid(), c_from_b = RandomRigid();
    const Eigen::Vector3d x = RandomVector();
    const Rigid3d c_from_a = c_from_b * b_from_a;
    EXPECT_LT((c_from_a * x - c_from_b * (b_from_a * x)).norm(), 1e-11);
    EXPECT_LT(((c_from_b * b_from_a).Inverse() * x - b_from_a.Inverse() * (c_from_b.Inverse() * x))
                  .norm(),
              1e-11);
  }
}

TEST(Rigid3d, DefaultIsIdentity) {
  const Eigen::Vector3d x(1, -2, 3);
  EXPECT_EQ(Rigid3d() * x, x);
}

TEST_F(RandomTransforms, RigCameraRowRoundTrip) {
  for (int i = 0; i < 20; ++i) {
    const Rigid3d sensor_from_rig = RandomRigid();
    const RigCameraRow row = ToRigCameraRow(RigId(3), CameraId(8), "right", sensor_from_rig);
    EXPECT_EQ(row.rig_id, RigId(3));
    EXPECT_EQ(row.camera_id, CameraId(8));
    EXPECT_EQ(row.role, "right");
    EXPECT_EQ(row.sensor_from_rig_q[0], sensor_from_rig.rotation.w());
    EXPECT_EQ(row.sensor_from_rig_q[1], sensor_from_rig.rotation.x());
    EXPECT_EQ(row.sensor_from_rig_t[2], sensor_from_rig.translation.z());
    const Rigid3d back = SensorFromRig(row);
    EXPECT_LT(back.rotation.angularDistance(sensor_from_rig.rotation), 1e-12);
    EXPECT_LT((back.translation - sensor_from_rig.translation).norm(), 1e-15);
    const Eigen::Vector3d x = RandomVector();
    EXPECT_LT((back * x - sensor_from_rig * x).norm(), 1e-12);
  }
}

TEST(SensorFromRig, NormalizesTheQuaternion) {
  RigCameraRow row;
  row.sensor_from_rig_q = {2, 0, 0, 0};
  const Rigid3d t = SensorFromRig(row);
  EXPECT_DOUBLE_EQ(t.rotation.norm(), 1.0);
  EXPECT_LT((t * Eigen::Vector3d(1, 2, 3) - Eigen::Vector3d(1, 2, 3)).norm(), 1e-15);
}

TEST(StereoRig, BaselineIsTheTranslationLength) {
  StereoRig rig;
  rig.right_from_left.translation = {-0.3, 0.4, 0};
  EXPECT_DOUBLE_EQ(rig.BaselineM(), 0.5);
}

}  // namespace
}  // namespace benthic
