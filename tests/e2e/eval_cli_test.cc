// benthic-eval as a user runs it, on a real benthic-synth survey: the ground truth against
// itself after known random motions (poses and global initialisation), a sparse cloud, the
// table subcommand, and every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "benthic/camera/calibration.h"
#include "benthic/eval/model.h"
#include "benthic/eval/poses.h"
#include "eval/shapes.h"
#include "benthic/geometry/obj.h"
#include "benthic/image/image_io.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;
using nlohmann::json;

std::string Eval(const std::string& args) {
  return Quote(Tool("benthic-eval")) + " --progress none " + args;
}

std::string EvalTable(const std::string& args) {
  return Quote(Tool("benthic-eval")) + " table --progress none " + args;
}

json ReadJson(const std::string& path) { return json::parse(ReadTextFile(path)); }

// A COLMAP images.txt of the survey's left and right cameras seen in a model frame
// model_from_gt (the right ones through the true rig).
void WriteModelImages(const std::string& path, const std::string& survey, const Sim3d& model_from_gt) {
  const Rigid3d right_from_left =
      ReadStereoCalibration({survey + "/gt/true_calibration.yaml"}, "m").right_from_left;
  std::ofstream out(path);
  out.precision(17);
  out << "# Image list with two lines of data per image:\n";
  int id = 1;
  for (const auto& [frame, rig_from_gt] : ReadGroundTruthPoses(survey + "/gt/poses.txt")) {
    for (const char* side : {"left", "right"}) {
      const Rigid3d cam_from_gt = side[0] == 'l' ? rig_from_gt : right_from_left * rig_from_gt;
      const Eigen::Matrix3d r =
          cam_from_gt.rotation.toRotationMatrix() * model_from_gt.rotation.transpose();
      const Eigen::Vector3d centre = model_from_gt * CameraCentre(cam_from_gt);
      const Eigen::Quaterniond q(r);
      const Eigen::Vector3d t = -(r * centre);
      char name[32];
      std::snprintf(name, sizeof name, "%s/%04d.png", side, frame);
      out << id++ << " " << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << " " << t.x()
          << " " << t.y() << " " << t.z() << " 1 " << name << "\n\n";
    }
  }
}

class EvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "tank";
    const CommandResult r = RunCommand(Quote(Tool("benthic-synth")) + " --progress none --scene "
                                       "tank --rig highend --scale 0.25 --frames 4 --out " +
                                       Quote(survey_));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    gt_ = ReadModel(survey_ + "/gt/mesh.ply");
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::string Gt() { return survey_ + "/gt/mesh.ply"; }

  static inline ScratchDir* dir_ = nullptr;
  static inline std::string survey_;
  static inline Model gt_;
  ScratchDir scratch_;
};

TEST_F(EvalCli, GroundTruthAgainstItselfAfterARandomSimilarity) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  const Sim3d model_from_gt = MakeSim(1 + 0.3 * u(rng), {u(rng), u(rng), u(rng)}, 20 * u(rng),
                                      {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
  const std::string model = scratch_ / "model.ply";
  WriteMeshPly(model, Moved(gt_, model_from_gt));
  WriteModelImages(scratch_ / "images.txt", survey_, model_from_gt);
  const CommandResult r = RunCommand(Eval(
      "--model " + Quote(model) + " --gt " + Quote(Gt()) + " --init poses --scale free "
      "--model-poses " + Quote(scratch_ / "images.txt") + " --samples 20000 --label self "
      "--out " + Quote(scratch_ / "eval")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = ReadJson(scratch_ / "eval/metrics.json");
  EXPECT_LT(m["model_to_gt"]["max"].get<double>(), 1e-4);
  EXPECT_LT(m["gt_to_model"]["max"].get<double>(), 1e-4);
  EXPECT_LT(m["hausdorff"]["symmetric"].get<double>(), 1e-4);
  EXPECT_NEAR(m["alignment"]["gt_from_model"]["scale"].get<double>(), 1 / model_from_gt.scale, 1e-5);
  EXPECT_EQ(m["poses"]["cameras"], 8);  // 4 frames, left and right
  EXPECT_LT(m["poses"]["position_m"]["max"].get<double>(), 1e-4);
  EXPECT_LT(m["poses"]["rotation_deg"]["max"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(m["thresholds"][0]["f_score"].get<double>(), 1.0);
  EXPECT_EQ(m["label"], "self");
  std::printf("synth self-test: scale %.4f, model->gt max %.3g m, mean %.3g m\n",
              model_from_gt.scale, m["model_to_gt"]["max"].get<double>(),
              m["model_to_gt"]["mean"].get<double>());
  for (const char* name : {"metrics.json", "table.md", "table.csv", "errors.ply", "histogram.svg",
                           "heatmap.png"}) {
    EXPECT_TRUE(fs::exists(scratch_ / ("eval/" + std::string(name)))) << name;
  }
  EXPECT_EQ(ReadModel(scratch_ / "eval/errors.ply").vertices.size(), gt_.vertices.size());
  EXPECT_EQ(cv::imread(scratch_ / "eval/heatmap.png").cols, 1024 + 130);
  EXPECT_NE(ReadTextFile(scratch_ / "eval/table.md").find("| self | 0.0000 |"), std::string::npos);
  // A second run into the same folder needs --force.
  const std::string again = Eval("--model " + Quote(Gt()) + " --gt " + Quote(Gt()) + " --out " +
                                 Quote(scratch_ / "eval"));
  const CommandResult refused = RunCommand(again);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
}

TEST_F(EvalCli, GlobalRegistrationFindsARigidMotion) {
  const Sim3d model_from_gt = MakeSim(1, {0.1, -0.2, 1}, 35, {0.4, -0.25, 0.1});
  const std::string model = scratch_ / "moved.ply";
  WriteMeshPly(model, Moved(gt_, model_from_gt));
  const CommandResult r = RunCommand(Eval("--model " + Quote(model) + " --gt " + Quote(Gt()) +
                                          " --init global --samples 20000 --out " +
                                          Quote(scratch_ / "eval")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = ReadJson(scratch_ / "eval/metrics.json");
  EXPECT_LT(m["model_to_gt"]["max"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(m["alignment"]["gt_from_model"]["scale"].get<double>(), 1);
  EXPECT_GT(m["alignment"]["global"]["fitness"].get<double>(), 0.5);
  EXPECT_TRUE(m["poses"].is_null());
}

TEST_F(EvalCli, SparsePointsAgainstTheGroundTruth) {
  // Every 50th vertex, 2 mm off the surface, as a COLMAP points3D.txt with images.txt beside.
  fs::create_directories(scratch_ / "sparse");
  std::ofstream points(scratch_ / "sparse/points3D.txt");
  points << "# 3D point list\n";
  for (std::size_t i = 0; i < gt_.vertices.size(); i += 50) {
    const Eigen::Vector3d p = gt_.vertices[i] + Eigen::Vector3d(0, 0, 0.002);
    points << i + 1 << " " << p.x() << " " << p.y() << " " << p.z() << " 128 128 128 0.5 1 1\n";
  }
  points.close();
  WriteModelImages(scratch_ / "sparse/images.txt", survey_, Sim3d());
  const CommandResult r = RunCommand(Eval("--model " + Quote(scratch_ / "sparse/points3D.txt") +
                                          " --gt " + Quote(Gt()) + " --init poses --icp=false "
                                          "--samples 20000 --out " + Quote(scratch_ / "eval")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = ReadJson(scratch_ / "eval/metrics.json");
  EXPECT_EQ(m["model"]["kind"], "point cloud");
  EXPECT_LE(m["model_to_gt"]["max"].get<double>(), 0.002 + 1e-6);
  EXPECT_GT(m["model_to_gt"]["median"].get<double>(), 0.0015);
  EXPECT_GT(m["gt_to_model"]["mean"].get<double>(), 0.002);  // a sparse cloud is incomplete
  EXPECT_LT(m["thresholds"][0]["completeness"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m["thresholds"][0]["accuracy"].get<double>(), 1.0);
  EXPECT_FALSE(m["photometric"].is_null());  // both sides have colour
  EXPECT_EQ(m["poses"]["cameras"], 8);  // 4 frames, left and right
}

// The surface the left cameras saw, from the survey's own depth maps (gt/depth: z along each
// left camera's axis at pixel centres): an independent record of what the cameras saw.
Model CloudFromDepthMaps(const std::string& survey) {
  const StereoRig rig = ReadStereoCalibration({survey + "/gt/true_calibration.yaml"}, "m");
  Model cloud;
  for (const auto& [frame, rig_from_world] : ReadGroundTruthPoses(survey + "/gt/poses.txt")) {
    char name[32];
    std::snprintf(name, sizeof name, "/gt/depth/%04d.tif", frame);
    const cv::Mat depth = cv::imread(survey + name, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(depth.type(), CV_32FC1) << name;
    const Rigid3d world_from_cam = rig_from_world.Inverse();
    for (int y = 0; y < depth.rows; ++y) {
      for (int x = 0; x < depth.cols; ++x) {
        const float d = depth.at<float>(y, x);
        if (!std::isfinite(d)) continue;
        const Eigen::Vector2d centre = ColmapFromOpenCvPixel({double(x), double(y)});
        cloud.vertices.push_back(world_from_cam * (d * CameraRayFromImage(rig.left, centre)));
      }
    }
  }
  return cloud;
}

TEST_F(EvalCli, GtVisibleScoresTheSurfaceTheCamerasSaw) {
  // A cloud of the seen surface only is complete over what --gt-visible keeps, and far from
  // complete over the whole mesh (most of the tank's floor is outside the 4 frames).
  const std::string cloud = scratch_ / "seen.ply";
  WriteMeshPly(cloud, CloudFromDepthMaps(survey_));
  const std::string common = "--model " + Quote(cloud) + " --gt " + Quote(Gt()) +
                             " --icp=false --samples 20000 --thresholds 5,10 --out ";
  const CommandResult r = RunCommand(Eval(common + Quote(scratch_ / "visible") + " --gt-visible"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("--gt-visible keeps"), std::string::npos) << r.err;
  const json m = ReadJson(scratch_ / "visible/metrics.json");
  const json& v = m["gt_visible"];
  ASSERT_FALSE(v.is_null());
  EXPECT_EQ(v["cameras"], 8);  // 4 frames, left and right
  EXPECT_EQ(v["gt_samples"], m["gt_to_model"]["count"]);
  const double share = v["kept_share"].get<double>();
  const double whole = m["thresholds"][0]["completeness"].get<double>();
  const double seen = v["thresholds"][0]["completeness"].get<double>();
  for (int t = 0; t < 2; ++t) {
    std::printf("--gt-visible: %.1f %% of the gt samples kept; at %s mm completeness %.4f (whole "
                "mesh %.4f), F %.4f (whole %.4f)\n", 100 * share, t ? "10" : "5",
                v["thresholds"][t]["completeness"].get<double>(),
                m["thresholds"][t]["completeness"].get<double>(),
                v["thresholds"][t]["f_score"].get<double>(),
                m["thresholds"][t]["f_score"].get<double>());
  }
  // Measured: 38.5 % kept; completeness 0.952 (samples only right cameras saw are not in the
  // left depth maps; see below), 0.427 over the whole mesh.
  EXPECT_GT(share, 0.2);
  EXPECT_LT(share, 0.6);
  EXPECT_GT(seen, 0.93);
  EXPECT_LT(whole, 0.5);
  EXPECT_DOUBLE_EQ(v["thresholds"][0]["accuracy"].get<double>(),
                   m["thresholds"][0]["accuracy"].get<double>());  // precision is unchanged
  EXPECT_GT(m["thresholds"][0]["accuracy"].get<double>(), 0.999);
  EXPECT_NE(ReadTextFile(scratch_ / "visible/table.md").find("| F@5mm visible | F@10mm visible |"),
            std::string::npos);
  // With right cameras that are the left ones (a rig of 1 um baseline), what is kept is what a
  // left camera sees, which is what the depth maps hold: the cloud is complete over it.
  StereoRig doubled = ReadStereoCalibration({survey_ + "/gt/true_calibration.yaml"}, "m");
  doubled.right = doubled.left;
  doubled.right_from_left = Rigid3d(Eigen::Quaterniond::Identity(), {1e-6, 0, 0});
  WriteStereoCalibration(doubled, scratch_ / "left_twice.yaml");
  ASSERT_EQ(RunCommand(Eval(common + Quote(scratch_ / "left") + " --gt-visible --gt-rig " +
                            Quote(scratch_ / "left_twice.yaml"))).exit_code, 0);
  const json left = ReadJson(scratch_ / "left/metrics.json")["gt_visible"];
  std::printf("seen by a left camera: %.1f %% of the gt samples; completeness at 5 mm %.4f\n",
              100 * left["kept_share"].get<double>(),
              left["thresholds"][0]["completeness"].get<double>());
  EXPECT_GT(left["thresholds"][0]["completeness"].get<double>(), 0.985);  // measured 0.993
  EXPECT_GT(left["kept_share"].get<double>(), share);  // one left camera is two cameras now
  // Without the flag the figures are the same and none over the visible part is written.
  ASSERT_EQ(RunCommand(Eval(common + Quote(scratch_ / "whole"))).exit_code, 0);
  const json w = ReadJson(scratch_ / "whole/metrics.json");
  EXPECT_TRUE(w["gt_visible"].is_null());
  EXPECT_EQ(w["thresholds"], m["thresholds"]);
  EXPECT_EQ(w["gt_to_model"], m["gt_to_model"]);
  EXPECT_EQ(ReadTextFile(scratch_ / "whole/table.md").find("visible"), std::string::npos);
}

TEST_F(EvalCli, TableOfSeveralRuns) {
  const Model small = MakeTerrain(40);
  WriteMeshPly(scratch_ / "gt.ply", small);
  WriteMeshPly(scratch_ / "up.ply", Moved(small, MakeSim(1, {0, 0, 1}, 0, {0, 0, 0.01})));
  const std::string common = " --gt " + Quote(scratch_ / "gt.ply") + " --samples 2000 --icp=false";
  ASSERT_EQ(RunCommand(Eval("--model " + Quote(scratch_ / "gt.ply") + common + " --label 'High-end "
                            "stereo' --out " + Quote(scratch_ / "a"))).exit_code, 0);
  const CommandResult b = RunCommand(Eval("--model " + Quote(scratch_ / "up.ply") + common +
                                          " --label 'Low-cost, mono' --progress jsonl --out " +
                                          Quote(scratch_ / "b")));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* step : {"distances model -> gt", "distances gt -> model"}) {  // JSON lines
    EXPECT_NE(b.out.find("\"step\":\"" + std::string(step) + "\""), std::string::npos) << b.out;
  }
  const CommandResult r = RunCommand(EvalTable( Quote(scratch_ / "a") + " " +
                                          Quote(scratch_ / "b/metrics.json") + " --out " +
                                          Quote(scratch_ / "t.md")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = ReadTextFile(scratch_ / "t.md");
  const auto first = md.find("| High-end stereo | 0.0000 |"), second = md.find("| Low-cost, mono |");
  EXPECT_NE(first, std::string::npos) << md;
  EXPECT_NE(second, std::string::npos) << md;
  EXPECT_LT(first, second);
  EXPECT_NE(ReadTextFile(scratch_ / "t.csv").find("\"Low-cost, mono\",0.00"), std::string::npos);
  // An existing table is replaced only with --force (it was overwritten silently).
  const std::string table = EvalTable(Quote(scratch_ / "a") + " --out " + Quote(scratch_ / "t.md"));
  const CommandResult again = RunCommand(table);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(ReadTextFile(scratch_ / "t.md"), md);
  EXPECT_EQ(RunCommand(table + " --force").exit_code, 0);
  EXPECT_NE(ReadTextFile(scratch_ / "t.md"), md);
  const CommandResult missing = RunCommand(EvalTable( Quote(scratch_ / "nothing") + " --out " +
                                                Quote(scratch_ / "u.md")));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find(scratch_ / "nothing"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(scratch_ / "u.md"));
}

TEST_F(EvalCli, TransformFileCropAndPhotometricDistance) {
  // The ground truth: a 1 m terrain coloured grey. The model: the same surface, its red raised
  // by 0.2, moved by a known similarity, plus a flap 0.5 m beyond the footprint and 0.3 m up.
  Model gt = MakeTerrain(40);
  gt.colours.assign(gt.vertices.size(), Eigen::Vector3f(0.4f, 0.4f, 0.4f));
  WriteMeshPly(scratch_ / "gt.ply", gt);
  Model model = gt;
  for (auto& c : model.colours) c.x() = 0.6f;
  const int base = static_cast<int>(model.vertices.size());
  for (const Eigen::Vector3d& corner : {Eigen::Vector3d(1.5, 0, 0.3), Eigen::Vector3d(2, 0, 0.3),
                                        Eigen::Vector3d(2, 1, 0.3), Eigen::Vector3d(1.5, 1, 0.3)}) {
    model.vertices.push_back(corner);
    model.colours.emplace_back(0.4f, 0.4f, 0.4f);
  }
  model.faces.emplace_back(base, base + 1, base + 2);
  model.faces.emplace_back(base, base + 2, base + 3);
  const Sim3d model_from_gt = MakeSim(2.5, {1, 1, 0}, 40, {3, -1, 2});
  WriteMeshPly(scratch_ / "model.ply", Moved(model, model_from_gt));
  std::ostringstream matrix;
  matrix.precision(17);
  matrix << "# gt_from_model\n" << model_from_gt.Inverse().Matrix() << "\n";
  WriteTextFile(scratch_ / "init.txt", matrix.str());
  const std::string common = " --model " + Quote(scratch_ / "model.ply") + " --gt " +
                             Quote(scratch_ / "gt.ply") + " --init " + Quote(scratch_ / "init.txt") +
                             " --icp=false --samples 20000 --crop ";
  ASSERT_EQ(RunCommand(Eval(common + "gt-bbox --out " + Quote(scratch_ / "crop"))).exit_code, 0);
  ASSERT_EQ(RunCommand(Eval(common + "none --out " + Quote(scratch_ / "all"))).exit_code, 0);
  const json crop = ReadJson(scratch_ / "crop/metrics.json");
  const json all = ReadJson(scratch_ / "all/metrics.json");
  EXPECT_LT(crop["model_to_gt"]["max"].get<double>(), 1e-5);  // float32 PLY coordinates
  EXPECT_GT(crop["crop"]["model_samples_dropped"].get<int>(), 0);
  EXPECT_GT(all["model_to_gt"]["max"].get<double>(), 0.3);
  EXPECT_EQ(all["crop"]["model_samples_dropped"], 0);
  EXPECT_NEAR(crop["alignment"]["gt_from_model"]["scale"].get<double>(), 0.4, 1e-12);
  // Red 0.6 against 0.4, quantised to 8 bits on both sides: 153 - 102 = 51 levels.
  EXPECT_NEAR(crop["photometric"]["mean"].get<double>(), 51 / 255.0, 1e-6);
  EXPECT_NEAR(crop["photometric"]["max"].get<double>(), 51 / 255.0, 1e-6);
  // (153, 102, 102) against (102, 102, 102): cos = (153 + 102 + 102) / (|(153, 102, 102)| sqrt 3).
  const double angle =
      std::acos((153.0 + 102 + 102) / (std::sqrt(153.0 * 153 + 2 * 102 * 102) * std::sqrt(3.0))) *
      180 / M_PI;
  EXPECT_NEAR(crop["photometric_angle_deg"]["mean"].get<double>(), angle, 1e-3);
  EXPECT_NEAR(crop["photometric_angle_deg"]["max"].get<double>(), angle, 1e-3);
}

TEST_F(EvalCli, TexturedObjIsJudgedByItsTextureInTheGroundTruthsUnits) {
  // The ground truth: a terrain of linear grey 0.4 (102). The model: the same terrain as an OBJ
  // textured by a one-texel image holding 0.4^(1/2.2) (it is encoded like the images), so with
  // --model-gamma 2.2 it matches but for 8-bit rounding, and without it is far off.
  Model gt = MakeTerrain(20);
  gt.colours.assign(gt.vertices.size(), Eigen::Vector3f::Constant(0.4f));
  WriteMeshPly(scratch_ / "gt.ply", gt);
  TriangleMesh model = gt;
  model.colours.clear();
  model.uvs.assign(3 * model.faces.size(), Eigen::Vector2f(0.5f, 0.5f));
  model.face_materials.assign(model.faces.size(), 0);
  model.materials = {{"texture", "t.png"}};
  WriteObj(scratch_ / "m.obj", model);
  const std::uint8_t encoded = static_cast<std::uint8_t>(std::lround(255 * std::pow(0.4, 1 / 2.2)));
  const std::uint8_t texel[] = {encoded, encoded, encoded};
  WriteImage8(scratch_ / "t.png", texel, 1, 1, 3);
  const std::string common = " --model " + Quote(scratch_ / "m.obj") + " --gt " +
                             Quote(scratch_ / "gt.ply") + " --icp=false --samples 5000 ";
  ASSERT_EQ(RunCommand(Eval(common + "--model-gamma 2.2 --out " + Quote(scratch_ / "g"))).exit_code, 0);
  ASSERT_EQ(RunCommand(Eval(common + "--out " + Quote(scratch_ / "l"))).exit_code, 0);
  const json g = ReadJson(scratch_ / "g/metrics.json");
  const json l = ReadJson(scratch_ / "l/metrics.json");
  const double decoded = std::pow(encoded / 255.0, 2.2);
  EXPECT_NEAR(g["photometric"]["mean"].get<double>(), std::sqrt(3.0) * std::abs(decoded - 102 / 255.0), 1e-5);
  EXPECT_LT(g["photometric"]["mean"].get<double>(), 0.005);
  EXPECT_NEAR(g["photometric_angle_deg"]["max"].get<double>(), 0, 1e-2);
  EXPECT_GT(l["photometric"]["mean"].get<double>(), 0.3);  // 0.66 against 0.4, per channel
  // A grey against a grey: one gain makes them equal (0.4 / 0.663), whatever the encoding.
  EXPECT_NEAR(l["photometric_scaled"]["gain"].get<double>(), (102 / 255.0) / (encoded / 255.0), 1e-5);
  EXPECT_LT(l["photometric_scaled"]["max"].get<double>(), 1e-5);
}

// A point 1e9 m away measured with --crop none, and a clip far below every error, once crashed
// the histogram and the colour scale (SIGSEGV) and left a partial --out.
TEST_F(EvalCli, FarPointsAndTinyClipsAreReportedNotCrashed) {
  const Model small = MakeTerrain(20);
  WriteMeshPly(scratch_ / "gt.ply", small);
  Model far;
  far.vertices = small.vertices;
  far.vertices.emplace_back(1e9, 0, 0);
  WriteMeshPly(scratch_ / "far.ply", far);
  const std::string common = " --gt " + Quote(scratch_ / "gt.ply") + " --icp=false --samples 500";
  for (const char* clip : {"1e-10", "1e-9", "0.05"}) {
    const std::string out = scratch_ / (std::string("out-") + clip);
    const CommandResult r = RunCommand(Eval("--model " + Quote(scratch_ / "far.ply") + common +
                                            " --crop none --clip " + clip + " --out " + Quote(out)));
    ASSERT_EQ(r.exit_code, 0) << clip << ": " << r.err;
    EXPECT_GT(ReadJson(out + "/metrics.json")["model_to_gt"]["max"].get<double>(), 9e8);
    EXPECT_FALSE(cv::imread(out + "/heatmap.png").empty()) << clip;
  }
  const CommandResult inf = RunCommand(Eval("--model " + Quote(scratch_ / "far.ply") + common +
                                            " --clip inf --out " + Quote(scratch_ / "inf")));
  EXPECT_EQ(inf.exit_code, 2);
  EXPECT_NE(inf.err.find("--clip"), std::string::npos) << inf.err;
  EXPECT_FALSE(fs::exists(scratch_ / "inf"));
}

TEST_F(EvalCli, BadInputExitsTwoNamingTheFileAndWritesNothing) {
  const Model small = MakeTerrain(20);
  WriteMeshPly(scratch_ / "gt.ply", small);
  WriteMeshPly(scratch_ / "far.ply", Moved(small, MakeSim(1, {0, 0, 1}, 0, {0, 0, 50})));
  WriteTextFile(scratch_ / "empty.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float "
                                        "x\nproperty float y\nproperty float z\nend_header\n");
  WriteTextFile(scratch_ / "fin.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 3\n"
                                      "property list uchar int vertex_indices\nend_header\n"
                                      "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n"
                                      "3 0 1 4\n");
  WriteTextFile(scratch_ / "nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                      "property float y\nproperty float z\nend_header\n"
                                      "0 0 0\nnan 0 0\n0 1 0\n");
  WriteTextFile(scratch_ / "notes.txt", "not a mesh\n");
  WriteTestImage(scratch_ / "photo.png", 8, 8);  // an image named .ply
  fs::copy_file(scratch_ / "photo.png", scratch_ / "image.ply");
  fs::create_directories(scratch_ / "p");  // not beside gt.ply, where they would be defaults
  WriteTextFile(scratch_ / "p/poses.txt", "# benthic-synth poses 1\n0 1 0 0 0 0 0 1\n");
  WriteTextFile(scratch_ / "p/images.txt", "1 1 0 0 0 0 0 1 1 left/0000.png\n\n");
  const std::string rig = Quote(survey_ + "/gt/true_calibration.yaml");
  const std::string tank_poses = Quote(survey_ + "/gt/poses.txt");
  fs::create_directories(scratch_ / "port");  // a survey rendered through a flat port
  WriteMeshPly(scratch_ / "port/mesh.ply", small);
  fs::copy_file(survey_ + "/gt/poses.txt", scratch_ / "port/poses.txt");
  fs::copy_file(survey_ + "/gt/true_calibration.yaml", scratch_ / "port/true_calibration.yaml");
  WriteTextFile(scratch_ / "port/port.yaml", "format: benthic-synth-port\nversion: 1\n");
  const std::string gt = Quote(scratch_ / "gt.ply");
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"--model " + gt + " --gt " + Quote(scratch_ / "empty.ply"), "empty.ply", "empty"},
      {"--model " + gt + " --gt " + Quote(scratch_ / "fin.ply"), "fin.ply", "not a manifold"},
      {"--model " + Quote(scratch_ / "notes.txt") + " --gt " + gt, "notes.txt", "not a PLY or OBJ"},
      {"--model " + Quote(scratch_ / "image.ply") + " --gt " + gt, "image.ply", "not a PLY file"},
      {"--model " + Quote(scratch_ / "nan.ply") + " --gt " + gt, "nan.ply", "non-finite"},
      {"--model " + Quote(scratch_ / "far.ply") + " --gt " + gt, "far.ply against", "no overlap after alignment"},
      {"--model " + Quote(scratch_ / "far.ply") + " --gt " + gt + " --icp=false", "far.ply",
       "no overlap after alignment"},
      {"--model " + gt + " --gt " + gt + " --init " + Quote(scratch_ / "notes.txt"), "notes.txt",
       "not a number"},
      {"--model " + gt + " --gt " + gt + " --init poses", "--model-poses", "--init poses needs"},
      {"--model " + gt + " --gt " + gt + " --thresholds 5,x", "--thresholds", "not a number"},
      {"--model " + gt + " --gt " + gt + " --thresholds 5,1e308", "--thresholds", "at most"},
      {"--model " + gt + " --gt " + gt + " --init poses --model-poses " + Quote(scratch_ / "p/images.txt") +
           " --gt-poses " + Quote(scratch_ / "p/poses.txt"), "images.txt against", "at least 2"},
      {"--model " + gt + " --gt " + gt + " --gt-visible", scratch_ / "poses.txt",
       "--gt-visible needs the survey's true poses"},
      {"--model " + gt + " --gt " + gt + " --gt-visible --gt-poses " +
           Quote(scratch_ / "p/poses.txt"), scratch_ / "true_calibration.yaml", "--gt-visible needs the survey's true calibration"},
      {"--model " + gt + " --gt " + gt + " --gt-visible --gt-rig " + rig + " --gt-poses " +
           Quote(scratch_ / "p/missing.txt"), "p/missing.txt", "cannot be read"},
      {"--model " + gt + " --gt " + gt + " --gt-visible --gt-poses " + tank_poses + " --gt-rig " +
           Quote(scratch_ / "p/missing.yaml"), "p/missing.yaml", "no such calibration file"},
      {"--model " + Quote(scratch_ / "port/mesh.ply") + " --gt " +
           Quote(scratch_ / "port/mesh.ply") + " --gt-visible", "port/port.yaml", "flat port"},
      {"--model " + Quote(scratch_ / "far.ply") + " --gt " + Quote(scratch_ / "far.ply") +
           " --gt-visible --gt-poses " + tank_poses + " --gt-rig " + rig, "far.ply", "none of the"},
  };
  for (const auto& [args, file, needle] : cases) {
    const CommandResult r = RunCommand(Eval(args + " --out " + Quote(scratch_ / "out")));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(scratch_ / "out")) << args;
  }
  // A bad run aimed at an earlier run's folder with --force leaves it as it was.
  ASSERT_EQ(RunCommand(Eval("--model " + gt + " --gt " + gt + " --samples 500 --out " +
                            Quote(scratch_ / "done"))).exit_code, 0);
  const auto before = FileNames(scratch_ / "done");
  const std::string metrics = ReadTextFile(scratch_ / "done/metrics.json");
  const CommandResult r = RunCommand(Eval("--force --model " + Quote(scratch_ / "far.ply") +
                                          " --gt " + gt + " --out " + Quote(scratch_ / "done")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(FileNames(scratch_ / "done"), before);
  EXPECT_EQ(ReadTextFile(scratch_ / "done/metrics.json"), metrics);
}

TEST_F(EvalCli, HelpListsEveryOption) {
  const CommandResult help = RunCommand(Eval("--help"));
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--model", "--gt", "--out", "--scale", "--init", "--crop", "--label",
                             "--icp", "--samples", "--max-distance", "--thresholds", "--clip",
                             "--model-poses", "--gt-poses", "--gt-visible", "needs the survey's",
                             "benthic-eval table"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
  EXPECT_EQ(help.out.find("--project"), std::string::npos);
  const CommandResult table = RunCommand(EvalTable("--help"));
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("runs"), std::string::npos) << table.out;
  const CommandResult dump = RunCommand(Eval("--dump-config --scale free"));
  EXPECT_EQ(dump.exit_code, 0);
  EXPECT_NE(dump.out.find("scale: \"free\""), std::string::npos) << dump.out;
  const CommandResult bad = RunCommand(Eval("--scale sometimes --model a --gt b --out c"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--scale"), std::string::npos);
}

}  // namespace
}  // namespace benthic
