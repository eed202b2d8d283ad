// Self-calibration and the calibration check on exact, noise-free correspondences: a guessed
// camera's focal length and k1, k2 come out exact; a survey whose cameras all look straight down
// (scaling f and every depth alike gives the same images) is reported as not constraining the
// focal length, and its calibration as not checkable; the check warns for a focal length 25 %
// short and not for the true one.
#include <gtest/gtest.h>

#include <algorithm>

#include "benthic/sfm/incremental_mapper.h"
#include "synthetic_scene.h"

namespace benthic {
namespace {

using testing::MakeScene;
using testing::SceneSpec;

SceneSpec MonoSpec(double tilt_rad) {
  SceneSpec spec;
  spec.stereo = false;
  spec.frames = 8;
  spec.across = 7;
  spec.points = 1500;
  spec.tilt_rad = tilt_rad;
  return spec;
}

// The scene's camera 1 with its focal length times `factor` and, when `zero_distortion`, no
// distortion (k1, k2, p1, p2 at 0).
void Misstate(SfmInput& input, double factor, bool zero_distortion) {
  Camera& camera = input.cameras.at(CameraId(1));
  camera.params[0] *= factor;
  camera.params[1] *= factor;
  if (zero_distortion) std::fill(camera.params.begin() + 4, camera.params.end(), 0.0);
}

TEST(SelfCalibration, GuessedCameraComesOutExact) {
  auto scene = MakeScene(MonoSpec(0.2));
  const Camera truth = scene.input.cameras.at(CameraId(1));
  Misstate(scene.input, 0.9, true);
  scene.input.guessed = {CameraId(1)};
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].model.images.size(), 8u);
  const Camera& refined = models[0].model.cameras.at(CameraId(1));
  EXPECT_NEAR(refined.Fx() / truth.Fx(), 1, 1e-7);
  EXPECT_NEAR(refined.Fy() / truth.Fy(), 1, 1e-7);  // fy / fx held from the guess
  EXPECT_NEAR(refined.params[4], truth.params[4], 1e-6);
  EXPECT_NEAR(refined.params[5], truth.params[5], 1e-5);
  EXPECT_NEAR(refined.params[6], truth.params[6], 1e-7);
  EXPECT_NEAR(refined.params[7], truth.params[7], 1e-7);
  EXPECT_EQ(refined.Cx(), truth.Cx());  // the principal point is held by default
  ASSERT_EQ(models[0].intrinsics.self_calibration.size(), 1u);
  const SelfCalibrationResult& r = models[0].intrinsics.self_calibration[0];
  EXPECT_DOUBLE_EQ(r.initial_focal_px, 0.9 * truth.Fx());
  EXPECT_DOUBLE_EQ(r.focal_px, refined.Fx());
  EXPECT_TRUE(r.covariance);
  EXPECT_TRUE(r.unconstrained.empty()) << r.unconstrained.front();
  // Noise-free: the deviations are those of the floor of the residuals' deviation, 0.1 px.
  EXPECT_LT(r.focal_std_px, 0.001 * r.focal_px);
  EXPECT_GT(r.coverage, 0.5);
  EXPECT_TRUE(models[0].intrinsics.checks.empty());  // a guessed camera is not checked
}

TEST(SelfCalibration, StereoRigWithGuessedCamerasComesOutExact) {
  SceneSpec spec;
  spec.tilt_rad = 0.2;
  spec.points = 1500;
  auto scene = MakeScene(spec);
  const SfmInput truth = scene.input;
  for (const CameraId c : {CameraId(1), CameraId(2)}) {
    Camera& camera = scene.input.cameras.at(c);
    camera.params[0] *= 1.1;
    camera.params[1] *= 1.1;
    std::fill(camera.params.begin() + 4, camera.params.end(), 0.0);
    scene.input.guessed.insert(c);
  }
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].model.frames.size(), 8u);
  ASSERT_EQ(models[0].intrinsics.self_calibration.size(), 2u);
  for (const CameraId c : {CameraId(1), CameraId(2)}) {  // each camera its own
    const Camera& refined = models[0].model.cameras.at(c);
    EXPECT_NEAR(refined.Fx() / truth.cameras.at(c).Fx(), 1, 1e-7) << c.value;
    EXPECT_NEAR(refined.params[4], truth.cameras.at(c).params[4], 1e-6) << c.value;
  }
}

TEST(SelfCalibration, CamerasLookingStraightDownLeaveTheFocalLengthUnconstrained) {
  SceneSpec spec = MonoSpec(0);
  spec.distorted = false;
  auto scene = MakeScene(spec);
  Misstate(scene.input, 0.9, false);
  scene.input.guessed = {CameraId(1)};
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models.size(), 1u);
  ASSERT_EQ(models[0].intrinsics.self_calibration.size(), 1u);
  const auto& unconstrained = models[0].intrinsics.self_calibration[0].unconstrained;
  ASSERT_FALSE(unconstrained.empty());
  EXPECT_EQ(unconstrained.front(), "focal");
}

TEST(CalibrationCheck, CamerasLookingStraightDownCannotCheckAFocalLength) {
  SceneSpec spec = MonoSpec(0);
  spec.distorted = false;  // held distortion would tell f from depth
  auto scene = MakeScene(spec);
  Misstate(scene.input, 0.9, false);  // given, not guessed: checked
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models[0].intrinsics.checks.size(), 1u);
  EXPECT_FALSE(models[0].intrinsics.checks[0].conclusive);
  EXPECT_FALSE(models[0].intrinsics.checks[0].warn);  // 10 % off, but the data cannot tell
}

TEST(SelfCalibration, PrincipalPointOnRequest) {
  auto scene = MakeScene(MonoSpec(0.2));
  const Camera truth = scene.input.cameras.at(CameraId(1));
  Camera& camera = scene.input.cameras.at(CameraId(1));
  camera.params[2] += 6;
  camera.params[3] -= 4;
  scene.input.guessed = {CameraId(1)};
  MapperOptions options;
  options.self_calibration.principal_point = true;
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), options);
  ASSERT_EQ(models.size(), 1u);
  const Camera& refined = models[0].model.cameras.at(CameraId(1));
  EXPECT_NEAR(refined.Cx(), truth.Cx(), 1e-4);
  EXPECT_NEAR(refined.Cy(), truth.Cy(), 1e-4);
  EXPECT_NEAR(refined.Fx(), truth.Fx(), 1e-4);
}

TEST(CalibrationCheck, WarnsForAFocalLength25PercentShortAndNotForTheTruth) {
  SceneSpec spec = MonoSpec(0.2);
  spec.frames = 7;
  spec.across = 6;
  spec.points = 1200;
  auto scene = MakeScene(spec);
  const double f = scene.input.cameras.at(CameraId(1)).Fx();
  {
    const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
    ASSERT_EQ(models[0].intrinsics.checks.size(), 1u);
    const CalibrationCheckResult& check = models[0].intrinsics.checks[0];
    EXPECT_EQ(check.camera_id, CameraId(1));
    EXPECT_TRUE(check.conclusive);
    EXPECT_FALSE(check.warn);
    EXPECT_NEAR(check.preferred_focal_px, f, 1e-6 * f);
    EXPECT_NEAR(check.error_px, 0, 1e-6);
  }
  Misstate(scene.input, 0.75, true);  // an in-air calibration under water, without distortion
  MapperOptions options;
  options.triangulation.max_error_px = 20;  // the wrong camera's model is far from exact
  options.registration.max_error_px = 20;
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), options);
  ASSERT_EQ(models.size(), 1u);
  ASSERT_EQ(models[0].intrinsics.checks.size(), 1u);
  const CalibrationCheckResult& check = models[0].intrinsics.checks[0];
  EXPECT_TRUE(check.conclusive);
  EXPECT_TRUE(check.warn);
  EXPECT_DOUBLE_EQ(check.focal_px, 0.75 * f);
  EXPECT_GT(check.focal_change, 0.03);  // the data want it longer
  EXPECT_LT(check.preferred_error_px, check.error_px);
  EXPECT_TRUE(models[0].intrinsics.self_calibration.empty());
}

}  // namespace
}  // namespace benthic
