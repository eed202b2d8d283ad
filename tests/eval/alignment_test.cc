// Coarse alignment: similarity algebra, 4x4 files, camera-centre fits (Umeyama and the transect
// case), pose matching and pose errors, and FPFH + RANSAC global registration.
#include <gtest/gtest.h>

#include "benthic/eval/coarse_alignment.h"
#include "benthic/eval/global_registration.h"
#include "benthic/eval/icp.h"
#include "benthic/eval/sampling.h"
#include "eval/shapes.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

TEST(Similarity, ComposeInvertAndMatrix) {
  const Sim3d a = MakeSim(2, {1, 2, 3}, 30, {1, 0, -1}), b = MakeSim(0.5, {0, 1, 0}, -70, {0, 3, 0});
  const Eigen::Vector3d x(0.3, -0.4, 2);
  EXPECT_LT(((a * b) * x - a * (b * x)).norm(), 1e-12);
  EXPECT_LT((a.Inverse() * (a * x) - x).norm(), 1e-12);
  EXPECT_LT(((a.Matrix() * x.homogeneous()).head<3>() - a * x).norm(), 1e-12);
  const Sim3d back = SimFromMatrix(a.Matrix(), "test");
  EXPECT_NEAR(back.scale, 2, 1e-12);
  EXPECT_NEAR(back.RotationDegrees(), 30, 1e-9);
}

TEST(Similarity, RefusesWhatIsNotASimilarity) {
  Eigen::Matrix4d shear = Eigen::Matrix4d::Identity();
  shear(0, 1) = 0.3;
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(2, 2) = -1;
  Eigen::Matrix4d projective = Eigen::Matrix4d::Identity();
  projective(3, 0) = 0.1;
  for (const auto& m : {shear, mirror, projective}) {
    EXPECT_NE(BadInputMessage([&] { SimFromMatrix(m, "t.txt"); }).find("t.txt"), std::string::npos);
  }
}

TEST(TransformFile, ReadsSixteenNumbers) {
  ScratchDir dir;
  const Sim3d s = MakeSim(1.5, {0, 0, 1}, 90, {1, 2, 3});
  std::ostringstream text;
  text.precision(17);
  text << "# gt_from_model\n" << s.Matrix() << "\n";
  WriteTextFile(dir / "t.txt", text.str());
  EXPECT_LT((ReadTransformFile(dir / "t.txt").Matrix() - s.Matrix()).norm(), 1e-12);
  WriteTextFile(dir / "short.txt", "1 0 0 0\n0 1 0 0\n");
  EXPECT_NE(BadInputMessage([&] { ReadTransformFile(dir / "short.txt"); }).find("needs 16"),
            std::string::npos);
  WriteTextFile(dir / "word.txt", "1 0 0 x\n");
  EXPECT_NE(BadInputMessage([&] { ReadTransformFile(dir / "word.txt"); }).find("'x'"),
            std::string::npos);
}

// Cameras at `centres` looking down, and the same cameras in a model frame model_from_gt.
std::vector<PosePair> Cameras(const std::vector<Eigen::Vector3d>& centres, const Sim3d& gt_from_model) {
  std::vector<PosePair> pairs;
  const Sim3d model_from_gt = gt_from_model.Inverse();
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Eigen::Quaterniond r(Eigen::AngleAxisd(M_PI + 0.05 * i, Eigen::Vector3d::UnitX()));
    PosePair p;
    p.gt_cam_from_world = Rigid3d(r, -(r * centres[i]));
    const Eigen::Matrix3d model_r = r.toRotationMatrix() * model_from_gt.rotation.transpose();
    const Eigen::Vector3d model_c = model_from_gt * centres[i];
    p.model_cam_from_world = Rigid3d(Eigen::Quaterniond(model_r), -(model_r * model_c));
    pairs.push_back(p);
  }
  return pairs;
}

TEST(CameraFit, UmeyamaOnALawnmowerAndOrientationsOnATransect) {
  const Sim3d truth = MakeSim(0.7, {1, -1, 2}, 50, {3, -2, 1});
  const std::vector<Eigen::Vector3d> lawnmower = {{0, 0, 2}, {1, 0, 2}, {2, 0, 2.1}, {2, 1, 2},
                                                  {1, 1, 1.9}, {0, 1, 2}};
  const std::vector<Eigen::Vector3d> transect = {{0, 0, 2}, {1, 0.001, 2}, {2, 0, 2.001}, {3, 0, 2}};
  for (const auto* centres : {&lawnmower, &transect}) {
    const auto pairs = Cameras(*centres, truth);
    const Sim3d fit = FitCameraCentres(pairs, true);
    EXPECT_LT((fit.Matrix() - truth.Matrix()).norm(), 1e-9);
    const PoseErrors errors = ComparePoses(pairs, fit);
    EXPECT_EQ(errors.cameras, centres->size());
    EXPECT_LT(errors.position_max, 1e-9);
    EXPECT_LT(errors.rotation_max, 1e-6);
    EXPECT_NEAR(FitCameraCentres(pairs, false).scale, 1, 1e-12);
  }
  const auto off = Cameras(lawnmower, truth);
  const PoseErrors e = ComparePoses(off, MakeSim(0.7, {1, -1, 2}, 50, {3.1, -2, 1}));
  EXPECT_NEAR(e.position_mean, 0.1, 1e-9);
  EXPECT_NEAR(e.position_rmse, 0.1, 1e-9);
  EXPECT_NE(BadInputMessage([&] { FitCameraCentres({off[0]}, true); }).find("at least 2"),
            std::string::npos);
}

TEST(Poses, ReadBothSidesAndMatchLeftImagesByFrameNumber) {
  ScratchDir dir;
  WriteTextFile(dir / "poses.txt", "# benthic-synth poses 1\n# c\n0 1 0 0 0 0 0 1\n"
                                   "1 0 1 0 0 0.5 0 1\n");
  WriteTextFile(dir / "images.txt",
                "# Image list\n1 1 0 0 0 0 0 1 1 left/0000.png\n10 20 1 -1 3\n"
                "2 1 0 0 0 0 0 2 1 right/0000.png\n\n3 0 1 0 0 0.5 0 1 1 left/0001.png\n\n"
                "4 1 0 0 0 0 0 1 1 left/0009.png\n\n");
  const auto gt = ReadGroundTruthPoses(dir / "poses.txt");
  const auto model = ReadColmapImages(dir / "images.txt");
  ASSERT_EQ(model.size(), 4u);
  EXPECT_EQ(model[2].name, "left/0001.png");
  const auto pairs = MatchPoses(model, gt);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].frame, 1);
  EXPECT_LT((CameraCentre(pairs[0].gt_cam_from_world) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  // With the true rig the right image matches too, at right_from_left * rig_from_world.
  const Rigid3d right_from_left(Eigen::Quaterniond::Identity(), {-0.1, 0, 0});
  const auto with_right = MatchPoses(model, gt, right_from_left);
  ASSERT_EQ(with_right.size(), 3u);
  EXPECT_EQ(with_right[1].name, "right/0000.png");
  EXPECT_LT((CameraCentre(with_right[1].gt_cam_from_world) - Eigen::Vector3d(0.1, 0, -1)).norm(),
            1e-12);
  // A mono model made from the left folder names its images without "left": all are left ones.
  std::vector<NamedPose> mono = {model[0], model[2]};
  mono[0].name = "0000.png";
  mono[1].name = "0001.png";
  const auto one_camera = MatchPoses(mono, gt, right_from_left);
  ASSERT_EQ(one_camera.size(), 2u);
  EXPECT_EQ(one_camera[1].frame, 1);
  EXPECT_LT((CameraCentre(one_camera[0].gt_cam_from_world) - Eigen::Vector3d(0, 0, -1)).norm(),
            1e-12);
  WriteTextFile(dir / "bad.txt", "0 1 0 0 0 0 0 1\n");
  EXPECT_NE(BadInputMessage([&] { ReadGroundTruthPoses(dir / "bad.txt"); }).find("bad.txt"),
            std::string::npos);
}

TEST(Poses, GroundTruthOfANewerVersionIsRefused) {
  ScratchDir dir;
  WriteTextFile(dir / "poses.txt", "# benthic-synth poses 2\n0 1 0 0 0 0 0 1\n");
  const std::string message = BadInputMessage([&] { ReadGroundTruthPoses(dir / "poses.txt"); });
  EXPECT_NE(message.find(dir / "poses.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("written by a newer benthic"), std::string::npos) << message;
}

TEST(GlobalRegistration, FpfhRansacThenIcpFindsALargeRigidMotion) {
  const Model gt = MakeTerrain(150, 2.0);
  const Sim3d truth = MakeSim(1, {0.2, 0.1, 1}, 60, {0.4, -0.3, 0.1});
  const Model model = Moved(gt, truth.Inverse());
  const auto model_points = SampleSurface(model, 60000, 1).points;
  GlobalRegistrationOptions options;
  options.voxel = 0.04;
  const GlobalRegistrationResult coarse =
      RegisterGlobally(model_points, SampleSurface(gt, 60000, 2).points, options);
  EXPECT_LT((coarse.gt_from_model.translation - truth.translation).norm(), 0.1);
  EXPECT_LT(Eigen::AngleAxisd(coarse.gt_from_model.rotation * truth.rotation.transpose()).angle(), 0.1);
  const IcpResult fine = RefineAlignment(TriangleSurface(gt), model_points, coarse.gt_from_model, {});
  EXPECT_LT((fine.gt_from_model.Matrix() - truth.Matrix()).norm(), 1e-6);
}

}  // namespace
}  // namespace benthic
