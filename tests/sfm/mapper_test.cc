// The incremental mapper on exact, noise-free correspondences: it must recover the true poses.
#include <gtest/gtest.h>

#include "benthic/core/error.h"
#include "benthic/sfm/incremental_mapper.h"
#include "synthetic_scene.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::MakeScene;
using testing::SceneSpec;

double AngleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * 180 / M_PI;
}

// The model's world is its start frame's rig frame (stereo) or its start image's camera with
// the second image at unit distance (mono): map the truth into it and compare every camera.
void ExpectPosesMatch(const Reconstruction& model, const testing::SyntheticScene& scene,
                      double scale_tolerance_free, double tolerance) {
  ASSERT_FALSE(model.images.empty());
  // The transform model_from_world of the truth: from the first registered image's pose.
  // Find the image whose model pose is the identity (the start).
  const ModelImage* start = nullptr;
  for (const auto& [id, image] : model.images) {
    if (image.cam_from_world.translation.norm() < 1e-12 &&
        image.cam_from_world.rotation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-12) {
      start = &image;
    }
  }
  ASSERT_NE(start, nullptr) << "no image at the identity";
  const auto truth_of = [&](const ModelImage& image) {
    const SfmImage& in = scene.input.images.at(image.image_id);
    const Rigid3d rig = scene.rig_from_world.at(in.frame_id);
    const bool right = scene.input.stereo && scene.input.frames.at(in.frame_id).sensors[1].image_id == image.image_id;
    return right ? scene.input.right_from_left.at(RigId(1)) * rig : rig;
  };
  const Rigid3d start_truth = truth_of(*start);
  // Scale: 1 in stereo; in mono, from the model's farthest camera.
  double scale = 1;
  if (scale_tolerance_free > 0) {
    double model_span = 0, true_span = 0;
    for (const auto& [id, image] : model.images) {
      const Rigid3d rel = truth_of(image) * start_truth.Inverse();
      model_span = std::max(model_span, image.cam_from_world.translation.norm());
      true_span = std::max(true_span, rel.translation.norm());
    }
    scale = model_span / true_span;
  }
  for (const auto& [id, image] : model.images) {
    const Rigid3d expected = truth_of(image) * start_truth.Inverse();
    EXPECT_LT(AngleDeg(image.cam_from_world.rotation, expected.rotation), tolerance * 180 / M_PI)
        << image.name;
    EXPECT_LT((image.cam_from_world.translation - scale * expected.translation).norm(), tolerance)
        << image.name;
  }
}

TEST(Mapper, StereoRecoversExactPoses) {
  const auto scene = MakeScene({});
  const Tracks tracks = BuildTracks(scene.input);
  const auto models = RunMapper(scene.input, tracks, MapperOptions{});
  ASSERT_EQ(models.size(), 1u);
  const Reconstruction& model = models[0].model;
  EXPECT_EQ(model.frames.size(), 8u);
  EXPECT_EQ(model.images.size(), 16u);
  EXPECT_TRUE(models[0].unregistered.empty());
  ExpectPosesMatch(model, scene, 0, 1e-6);
  // Metric: the points are where the scene's are, in the start frame's coordinates.
  EXPECT_GT(model.points.size(), 1000u);
  for (const auto& [id, point] : model.points) {
    EXPECT_NEAR(point.error, 0, 1e-6);
  }
}

TEST(Mapper, MonoRecoversExactPosesUpToScale) {
  SceneSpec spec;
  spec.stereo = false;
  spec.frames = 10;
  spec.across = 9;
  const auto scene = MakeScene(spec);
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].model.images.size(), 10u);
  EXPECT_TRUE(models[0].model.frames.empty());
  ExpectPosesMatch(models[0].model, scene, 1, 1e-6);
}

TEST(Mapper, MonoStartsFromTheEssentialMatrixWhenPairsCarryNoPose) {
  SceneSpec spec;
  spec.stereo = false;
  spec.frames = 10;
  spec.across = 9;
  spec.relative_poses = false;  // as colmap's matchers store them
  const auto scene = MakeScene(spec);
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].model.images.size(), 10u);
  ExpectPosesMatch(models[0].model, scene, 1, 1e-6);
}

TEST(Mapper, DisconnectedSurveyGivesTheLargestModelFirst) {
  SceneSpec spec;
  spec.frames = 9;
  spec.gap_after = {5};
  const auto scene = MakeScene(spec);
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(models[0].model.frames.size(), 6u);
  EXPECT_EQ(models[1].model.frames.size(), 3u);
  EXPECT_EQ(models[0].unregistered.size(), 3u);
  ExpectPosesMatch(models[0].model, scene, 0, 1e-6);
  ExpectPosesMatch(models[1].model, scene, 0, 1e-6);
}

TEST(Mapper, MonoPureRotationIsReportedAsNoParallax) {
  SceneSpec spec;
  spec.stereo = false;
  spec.pure_rotation = true;
  spec.relative_poses = false;  // the start is estimated from the matches, as for real data
  spec.across = 7;
  const auto scene = MakeScene(spec);
  const std::string message = testing::BadInputMessage(
      [&] { RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{}); });
  EXPECT_NE(message.find("parallax"), std::string::npos) << message;
  EXPECT_NE(message.find("rotated"), std::string::npos) << message;
}

TEST(Mapper, RefiningTheRigMovesItTowardsTheTruth) {
  auto scene = MakeScene({});
  const Rigid3d truth = scene.input.right_from_left.at(RigId(1));
  // 1.8 mm off across the baseline (its direction; its length is indistinguishable from the
  // scale of the scene, so the prior holds that).
  Rigid3d given = truth;
  given.translation += Eigen::Vector3d(0, -0.0015, 0.001);
  scene.input.right_from_left[RigId(1)] = given;
  MapperOptions o;
  o.bundle.refine_rig = true;
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), o);
  const Rigid3d refined = models[0].model.rigs.at(RigId(1)).right_from_left;
  EXPECT_LT((refined.translation - truth.translation).norm(),
            0.3 * (given.translation - truth.translation).norm());
  // Held by default: the given calibration is kept.
  const auto held = RunMapper(scene.input, BuildTracks(scene.input), MapperOptions{});
  EXPECT_EQ(held[0].model.rigs.at(RigId(1)).right_from_left.translation, given.translation);
}

TEST(Mapper, RefiningIntrinsicsMovesTheFocalLengthTowardsTheTruth) {
  auto scene = MakeScene({});
  const double truth = scene.input.cameras.at(CameraId(1)).params[0];
  scene.input.cameras[CameraId(1)].params[0] = truth * 1.003;  // 0.3 % off
  MapperOptions o;
  o.bundle.refine_intrinsics = true;
  const auto models = RunMapper(scene.input, BuildTracks(scene.input), o);
  const double refined = models[0].model.cameras.at(CameraId(1)).params[0];
  // A downward camera over a nearly flat floor tells focal length and range apart only weakly.
  EXPECT_LT(std::abs(refined - truth), 0.5 * 0.003 * truth) << refined << " against " << truth;
  // The principal point is not refined.
  EXPECT_EQ(models[0].model.cameras.at(CameraId(1)).params[2], scene.input.cameras.at(CameraId(1)).params[2]);
}

// Coarse keypoints that follow the camera a little (as shading features do under a vehicle's
// own lamps): every fourth point's keypoints, at scale 8 px, sit 0.15 px x frame index along the
// direction of travel from the truth in both images of each frame, so across frames they show
// less motion than there was and the stereo matches none. Weighting by scale leaves the fine
// keypoints, which are exact, to decide the poses.
TEST(Mapper, CoarseKeypointsWeighLessWithScaleSigma) {
  auto scene = MakeScene({});
  for (auto& [id, image] : scene.input.images) {
    const int frame = static_cast<int>(image.frame_id.value) - 1;
    image.scales.assign(image.keypoints.size(), 1.0f);
    for (std::size_t k = 0; k < image.keypoints.size(); k += 4) {
      image.scales[k] = 8;
      image.keypoints[k].x() += 0.15 * frame;
    }
  }
  const auto worst_centre_error = [&](double scale_sigma_px) {
    MapperOptions o;
    o.bundle.scale_sigma_px = scale_sigma_px;
    const auto models = RunMapper(scene.input, BuildTracks(scene.input), o);
    EXPECT_EQ(models.size(), 1u);
    EXPECT_EQ(models[0].model.frames.size(), 8u);
    // Both models start from the same frame, so their worlds are the same: the worst of the
    // frames' rig centres against the truth moved into that world.
    const ModelFrame* start = nullptr;
    for (const auto& [id, frame] : models[0].model.frames) {
      if (frame.rig_from_world.translation.norm() < 1e-12) start = &frame;
    }
    EXPECT_NE(start, nullptr);
    if (!start) return 0.0;
    const Rigid3d start_truth = scene.rig_from_world.at(start->frame_id);
    double worst = 0;
    for (const auto& [id, frame] : models[0].model.frames) {
      const Rigid3d expected = scene.rig_from_world.at(id) * start_truth.Inverse();
      worst = std::max(worst, (CentreOf(frame.rig_from_world) - CentreOf(expected)).norm());
    }
    return worst;
  };
  const double alike = worst_centre_error(0);
  const double weighted = worst_centre_error(1);
  EXPECT_GT(alike, 1e-4) << "the coarse keypoints' error should show when all weigh alike";
  EXPECT_LT(weighted, 0.15 * alike) << "weighted " << weighted << " m against " << alike << " m";
}

TEST(Mapper, SameInputSameModel) {
  const auto scene = MakeScene({});
  const Tracks tracks = BuildTracks(scene.input);
  const auto a = RunMapper(scene.input, tracks, MapperOptions{});
  const auto b = RunMapper(scene.input, tracks, MapperOptions{});
  ASSERT_EQ(a[0].model.images.size(), b[0].model.images.size());
  for (const auto& [id, image] : a[0].model.images) {
    const ModelImage& other = b[0].model.images.at(id);
    EXPECT_EQ(image.cam_from_world.translation, other.cam_from_world.translation);
    EXPECT_EQ(image.cam_from_world.rotation.coeffs(), other.cam_from_world.rotation.coeffs());
  }
  EXPECT_EQ(a[0].model.points.size(), b[0].model.points.size());
}

}  // namespace
}  // namespace benthic
