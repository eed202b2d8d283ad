// benthic-sfm on a small synthetic survey, as a user runs it: stereo and mono models against the
// ground-truth poses, the real colmap reading the model, import of colmap's own model, bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "benthic/camera/calibration.h"
#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "benthic/eval/coarse_alignment.h"
#include "benthic/eval/poses.h"
#include "benthic/image/image.h"
#include "benthic/model/colmap_model.h"
#include "benthic/sfm/sfm.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

struct Accuracy {
  std::size_t cameras = 0;
  double rigid_rmse = 0;  // camera centres after a rigid fit, metres
  double sim_rmse = 0;    // after a similarity fit (model units mapped to metres)
  double sim_scale = 0;
};

// The model's cameras against benthic-synth's ground truth.
Accuracy Compare(const std::string& sparse, const std::string& survey) {
  const auto truth = ReadGroundTruthPoses(survey + "/gt/poses.txt");
  const StereoRig rig = ReadStereoCalibration({survey + "/gt/true_calibration.yaml"}, "m");
  const auto pairs = MatchPoses(ReadColmapImages(sparse + "/images.txt"), truth, rig.right_from_left);
  Accuracy a;
  a.cameras = pairs.size();
  a.rigid_rmse = ComparePoses(pairs, FitCameraCentres(pairs, false)).position_rmse;
  const Sim3d sim = FitCameraCentres(pairs, true);
  a.sim_rmse = ComparePoses(pairs, sim).position_rmse;
  a.sim_scale = sim.scale;
  return a;
}

// One survey for the suite: 12 frames of the tank at 340 x 256 with two scale bars, matched in
// both modes.
class SfmCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    stereo_ = *dir_ / "stereo";
    mono_ = *dir_ / "mono";
    RunOk(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig highend --scale 0.25 "
        "--frames 12 --scale-bars 2 --out " + Quote(survey_));
    RunOk(InitStereo(stereo_, survey_));
    RunOk(Stage("benthic-colour", stereo_));
    RunOk(Stage("benthic-features", stereo_));
    fs::copy(stereo_, mono_, fs::copy_options::recursive);
    RunOk(Stage("benthic-match", stereo_, "--pairs sequential --overlap 5"));
    RunOk(Stage("benthic-match", mono_, "--mono --pairs sequential --overlap 5"));
  }
  static void TearDownTestSuite() { delete dir_; }

  std::string Copy(const std::string& from, const std::string& name) {
    const std::string p = scratch_ / name;
    fs::copy(from, p, fs::copy_options::recursive);
    return p;
  }

  static ScratchDir* dir_;
  static std::string survey_, stereo_, mono_;
  ScratchDir scratch_;
};
ScratchDir* SfmCli::dir_ = nullptr;
std::string SfmCli::survey_, SfmCli::stereo_, SfmCli::mono_;

TEST_F(SfmCli, StereoModelIsMetricAndNearTheTruth) {
  const std::string p = Copy(stereo_, "p");
  const CommandResult r = RunCommand(Stage("benthic-sfm", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("24 images (12 frames of 12) registered"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scale check"), std::string::npos) << r.err;
  for (const std::string f : {"cameras.txt", "images.txt", "points3D.txt", "rig.txt",
                              "statistics.json"}) {
    EXPECT_TRUE(fs::exists(p + "/sparse/" + f)) << f;
  }
  const Accuracy a = Compare(p + "/sparse", survey_);
  EXPECT_EQ(a.cameras, 24u);
  // 12 frames over 2.7 m, 340 x 256 images (f = 350 px: 4.6 mm per pixel at 1.6 m). Measured:
  // 6.1 mm after a rigid fit, scale 1.0039 (the end frames are the least constrained); the
  // full-size figures are in benchmarks/sfm/RESULTS.md.
  EXPECT_LT(a.rigid_rmse, 0.012) << a.rigid_rmse;
  EXPECT_NEAR(a.sim_scale, 1.0, 0.01);
  const Reconstruction model = ReadColmapModel(p + "/sparse");
  EXPECT_EQ(model.frames.size(), 12u);
  EXPECT_GT(model.points.size(), 500u);
  // Each point's colour is the mean of the colour-corrected images at its observations,
  // sampled bilinearly at the 2D points.
  const Project project = Project::Open(p);
  const auto colour = project.VariantPaths("colour");
  std::map<ImageId, Image> images;
  for (const auto& [id, image] : model.images) images.emplace(id, ReadImage(colour.at(id)));
  const auto bilinear = [](const Image& image, const Eigen::Vector2d& xy, int k) {
    const double x = xy.x() - 0.5, y = xy.y() - 0.5;
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const double fx = x - x0, fy = y - y0;
    const auto at = [&](int u, int v) {
      return image.Pixels()[(std::size_t(v) * image.Width() + u) * image.Channels() + k];
    };
    return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
           fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
  };
  double difference = 0;
  for (const auto& [id, point] : model.points) {
    for (int k = 0; k < 3; ++k) {
      double mean = 0;
      for (const TrackElement& e : point.track) {
        mean += bilinear(images.at(e.image_id), model.images.at(e.image_id).points2d[e.point2d_idx], k);
      }
      difference += std::abs(point.rgb[k] / 255.0 - mean / point.track.size());
    }
  }
  EXPECT_LT(difference / (3 * model.points.size()), 0.003);  // 8-bit rounding: 0.001 on average
  Database db = Database::Open(DatabasePathOf(p));
  EXPECT_EQ(db.ReadStageRuns().back().stage, "sfm");
  EXPECT_EQ(db.ReadStageRuns().back().outcome, "success");
}

// While the model grows, bundle adjustments end at --interim-tolerance (1e-5); the model's last
// global adjustment ends at 1e-6. Against interim adjustments run to 1e-8, the local ones take
// fewer iterations (the debug log's mean) and the cameras are as good. Measured: 4.55 against
// 7.45 iterations; 2.37 against 2.29 mm after a rigid fit (1e-6 gives 2.35: where
// Levenberg-Marquardt stops moves it by that much), scale 1.00194 against 1.00185.
TEST_F(SfmCli, InterimAdjustmentsEndAtTheirToleranceAndKeepTheCameras) {
  const auto run = [&](const std::string& name, const std::string& options) {
    const std::string p = Copy(stereo_, name);
    const CommandResult r = RunCommand(Stage("benthic-sfm", p, "--log-level debug " + options));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string key = "local adjustments ";
    const std::size_t at = r.err.find(key);
    EXPECT_NE(at, std::string::npos) << r.err;
    if (at == std::string::npos) return std::make_pair(0.0, Accuracy{});
    // "local adjustments 1.2 s (5.40 iterations each)"
    const std::size_t open = r.err.find('(', at);
    const double iterations = std::stod(r.err.substr(open + 1));
    return std::make_pair(iterations, Compare(p + "/sparse", survey_));
  };
  const auto [tight_iterations, tight] = run("tight", "--interim-tolerance 1e-8");
  const auto [iterations, a] = run("default", "");
  EXPECT_LT(iterations, 0.9 * tight_iterations) << iterations << " against " << tight_iterations;
  EXPECT_EQ(a.cameras, tight.cameras);
  EXPECT_LT(a.rigid_rmse, 1.1 * tight.rigid_rmse)
      << a.rigid_rmse << " m against " << tight.rigid_rmse << " m";
  EXPECT_LT(std::abs(a.sim_scale - 1), std::abs(tight.sim_scale - 1) + 3e-4)
      << a.sim_scale << " against " << tight.sim_scale;
}

TEST_F(SfmCli, ColmapReadsTheModel) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  const std::string p = Copy(stereo_, "p");
  ASSERT_EQ(RunCommand(Stage("benthic-sfm", p)).exit_code, 0);
  const CommandResult analysed = RunCommand(Quote(Colmap()) + " model_analyzer --path " + Quote(p + "/sparse"));
  ASSERT_EQ(analysed.exit_code, 0) << analysed.err;
  EXPECT_NE((analysed.out + analysed.err).find("Registered images: 24"), std::string::npos)
      << analysed.out << analysed.err;
}

TEST_F(SfmCli, MonoModelIsNearTheTruthAfterASimilarity) {
  const std::string s = Copy(stereo_, "s");
  const std::string m = Copy(mono_, "m");
  ASSERT_EQ(RunCommand(Stage("benthic-sfm", s)).exit_code, 0);
  const CommandResult r = RunCommand(Stage("benthic-sfm", m, "--mode mono"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(m + "/sparse/rig.txt"));
  const Accuracy stereo = Compare(s + "/sparse", survey_);
  const Accuracy mono = Compare(m + "/sparse", survey_);
  EXPECT_GE(mono.cameras, 22u);
  // Measured 2.6 mm (stereo: 5.1 mm; on these small images, with left images only across
  // frames, the stereo constraint adds less than mono's four times as many cross-frame pairs;
  // the full-size comparison is in benchmarks/sfm/RESULTS.md).
  EXPECT_LT(mono.sim_rmse, 0.01) << mono.sim_rmse;
  EXPECT_LT(stereo.sim_rmse, 0.01) << stereo.sim_rmse;
  const std::string statistics = ReadTextFile(m + "/sparse/statistics.json");
  EXPECT_NE(statistics.find("\"mode\": \"mono\""), std::string::npos) << statistics;
  EXPECT_EQ(statistics.find("baseline"), std::string::npos) << statistics;  // no rig in mono
  // The true calibration passes the calibration check, in both modes.
  for (const std::string& model : {s, m}) {
    const nlohmann::json checks =
        nlohmann::json::parse(ReadTextFile(model + "/sparse/statistics.json"))["calibration_check"];
    ASSERT_EQ(checks.size(), 2u) << model;  // the left and right cameras
    for (const auto& check : checks) EXPECT_FALSE(check["warn"].get<bool>()) << check.dump();
  }
}

// Sets a camera's parameters in the database (OPENCV: fx fy cx cy k1 k2 p1 p2).
void SetCameraParams(const std::string& project, int camera, const std::vector<double>& params) {
  std::string hex;
  for (const double value : params) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &value, sizeof bytes);
    for (const unsigned char b : bytes) {
      char digits[3];
      std::snprintf(digits, sizeof digits, "%02X", b);
      hex += digits;
    }
  }
  Database::Open(DatabasePathOf(project))
      .Execute("UPDATE cameras SET params = X'" + hex + "' WHERE camera_id = " +
               std::to_string(camera));
}

TEST_F(SfmCli, GuessedCamerasAreSelfCalibratedAndAWrongCalibrationIsCaught) {
  const StereoRig truth = ReadStereoCalibration({survey_ + "/gt/true_calibration.yaml"}, "m");
  const double f = truth.left.Fx(), w = truth.left.width, h = truth.left.height;
  // A calibration made in air (25 % short, no distortion) is warned about, naming the camera.
  const std::string air = Copy(mono_, "air");
  for (const int camera : {1, 2}) SetCameraParams(air, camera, {0.75 * f, 0.75 * f, w / 2, h / 2, 0, 0, 0, 0});
  CommandResult r = RunCommand(Stage("benthic-sfm", air, "--mode mono"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("camera 1 (left/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--self-calibrate"), std::string::npos) << r.err;
  nlohmann::json statistics = nlohmann::json::parse(ReadTextFile(air + "/sparse/statistics.json"));
  ASSERT_EQ(statistics["calibration_check"].size(), 2u);
  for (const auto& check : statistics["calibration_check"]) {
    EXPECT_TRUE(check["warn"].get<bool>()) << check.dump();
    EXPECT_GT(check["focal_change"].get<double>(), 0.1) << check.dump();
  }
  // The same cameras marked as guesses (benthic-init's mark) are self-calibrated. These small
  // images (340 x 256, 12 frames looking down) fix a focal length to about 2 % only (measured
  // 7.2 px of 350): it comes out 7 % long and is reported as not constrained; the model is
  // still near the truth. (benchmarks/sfm/RESULTS.md has the figures on larger surveys.)
  for (const int camera : {1, 2}) {
    Database::Open(DatabasePathOf(air)).SetMeta("intrinsics." + std::to_string(camera), "default");
  }
  r = RunCommand(Stage("benthic-sfm", air, "--mode mono --force"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  statistics = nlohmann::json::parse(ReadTextFile(air + "/sparse/statistics.json"));
  EXPECT_TRUE(statistics["calibration_check"].empty());
  ASSERT_EQ(statistics["self_calibration"].size(), 2u);
  for (const auto& camera : statistics["self_calibration"]) {
    const double refined = camera["focal_px"].get<double>();
    EXPECT_DOUBLE_EQ(camera["initial_focal_px"].get<double>(), 0.75 * f);
    EXPECT_LT(std::abs(refined - f), 0.1 * f) << camera.dump();  // the guess was 25 % off
    // Where it says the focal length is constrained, it is within 3 sigma of the truth.
    const auto& unconstrained = camera["unconstrained"];
    if (std::find(unconstrained.begin(), unconstrained.end(), "focal") == unconstrained.end()) {
      EXPECT_LT(std::abs(refined - f), 3 * camera["focal_std_px"].get<double>()) << camera.dump();
    }
  }
  const Accuracy a = Compare(air + "/sparse", survey_);
  EXPECT_GE(a.cameras, 22u);
  EXPECT_LT(a.sim_rmse, 0.01) << a.sim_rmse;
}

// The survey's two scale bars (benthic-synth --scale-bars 2) set a mono model's arbitrary scale
// to metres; the file's content is one of the stage's inputs; a bad file is refused naming it
// and the bar.
TEST_F(SfmCli, ScaleBarsSetAMonoModelsScale) {
  const std::string m = Copy(mono_, "m");
  const std::string bars = survey_ + "/scale_bars.yaml";
  const CommandResult r = RunCommand(Stage("benthic-sfm", m, "--mode mono --scale-bars " + Quote(bars)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("scale bars: the model scaled by"), std::string::npos) << r.err;
  const Accuracy a = Compare(m + "/sparse", survey_);
  // Measured 1.0029: the camera centres' scale, which the end frames, the least constrained,
  // pull off by a few tenths of a percent (the stereo model's above is 1.0039).
  EXPECT_NEAR(a.sim_scale, 1.0, 0.005);
  const std::string statistics = ReadTextFile(m + "/sparse/statistics.json");
  EXPECT_NE(statistics.find("\"bars_used\": 2"), std::string::npos) << statistics;
  // The digest follows the file's content.
  SfmOptions o;
  o.mode = "mono";
  o.scale_bars = scratch_ / "bars.yaml";
  fs::copy_file(bars, o.scale_bars);
  const std::string before = SfmInputsDigest(o, Project::Open(m));
  std::string text = ReadTextFile(o.scale_bars);
  text.replace(text.find("length_m: 0.6"), 13, "length_m: 0.7");
  WriteTextFile(o.scale_bars, text);
  EXPECT_NE(SfmInputsDigest(o, Project::Open(m)), before);
  // An image that is not in the project: exit 2 naming the file and the bar; the model stays.
  const std::string model = ReadTextFile(m + "/sparse/points3D.txt");
  const std::size_t image = text.find("{image: ") + 8;
  text.replace(image, text.find(',', image) - image, "left/9999.png");
  WriteTextFile(o.scale_bars, text);
  const CommandResult bad = RunCommand(Stage("benthic-sfm", m, "--mode mono --force --scale-bars " +
                                             Quote(o.scale_bars)));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bars.yaml: bar "), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("left/9999.png"), std::string::npos) << bad.err;
  EXPECT_EQ(ReadTextFile(m + "/sparse/points3D.txt"), model);
}

TEST_F(SfmCli, ExistingModelIsKeptUnlessForcedAndRunsRepeat) {
  const std::string p = Copy(stereo_, "p");
  ASSERT_EQ(RunCommand(Stage("benthic-sfm", p)).exit_code, 0);
  const std::string first = ReadTextFile(p + "/sparse/images.txt");
  const std::string points = ReadTextFile(p + "/sparse/points3D.txt");
  // What killed runs leave (a pid that is not running): sfm's new model, the previous one moved
  // aside between its two renames, a colour copy's temporary. The next run, whatever it then
  // does, puts the model back and removes the rest (they were never removed).
  ASSERT_NE(kill(999999, 0), 0);
  fs::rename(p + "/sparse", p + "/.sparse.old-999999");
  WriteTextFile(p + "/.sparse.tmp-999999/images.txt", "partial");
  WriteTextFile(p + "/images/colour/left/.0001.tmp-999999-0.png", "partial");
  const CommandResult again = RunCommand(Stage("benthic-sfm", p));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("is not empty"), std::string::npos) << again.err;
  EXPECT_EQ(ReadTextFile(p + "/sparse/images.txt"), first);
  for (const char* left : {"/.sparse.old-999999", "/.sparse.tmp-999999",
                           "/images/colour/left/.0001.tmp-999999-0.png"}) {
    EXPECT_FALSE(fs::exists(p + left)) << left;
  }
  ASSERT_EQ(RunCommand(Stage("benthic-sfm", p, "--force")).exit_code, 0);
  EXPECT_EQ(ReadTextFile(p + "/sparse/images.txt"), first);  // deterministic
  EXPECT_EQ(ReadTextFile(p + "/sparse/points3D.txt"), points);  // colours included
  EXPECT_EQ(FileNames(p).count(".sparse.tmp"), 0u);
}

TEST_F(SfmCli, SeparateSurveyPartsGiveTheLargestModelOrAll) {
  // Cut every match between frames 0-6 (images 1-14) and frames 7-11 (images 15-24).
  const std::string p = Copy(stereo_, "p");
  Database::Open(DatabasePathOf(p)).Execute(
      "DELETE FROM two_view_geometries WHERE pair_id / 2147483647 <= 14 AND pair_id % 2147483647 > 14;");
  CommandResult r = RunCommand(Stage("benthic-sfm", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("fall into 2 separate models"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5 frame(s) not registered"), std::string::npos) << r.err;
  EXPECT_EQ(ReadColmapModel(p + "/sparse").frames.size(), 7u);
  EXPECT_FALSE(fs::exists(p + "/sparse/models"));
  r = RunCommand(Stage("benthic-sfm", p, "--force --all-models"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadColmapModel(p + "/sparse").frames.size(), 7u);
  EXPECT_EQ(ReadColmapModel(p + "/sparse/models/1").frames.size(), 5u);
}

TEST_F(SfmCli, ColmapModelIsImported) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  const std::string p = Copy(stereo_, "p");
  const std::string out = scratch_ / "colmap";
  fs::create_directories(out);
  const std::string root = *Database::Open(DatabasePathOf(p)).Meta("image_root");
  RunOk(Quote(Colmap()) + " mapper --database_path " + Quote(DatabasePathOf(p)) + " --image_path " +
      Quote(root) + " --output_path " + Quote(out) + " --Mapper.num_threads 2 "
      "--Mapper.extract_colors 0");
  // colmap writes binary models: benthic reads those as they are.
  CommandResult r = RunCommand(Stage("benthic-sfm", p, "--import-colmap " + Quote(out + "/0")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("scaled by"), std::string::npos) << r.err;
  const Reconstruction model = ReadColmapModel(p + "/sparse");
  EXPECT_GE(model.images.size(), 12u);
  EXPECT_TRUE(model.frames.empty());  // colmap posed the right images on their own
  // colmap's own poses (measured: 20 images, 7.1 mm after a similarity fit), in metres through
  // the calibrated baseline (measured scale 1.013).
  const Accuracy a = Compare(p + "/sparse", survey_);
  EXPECT_EQ(a.cameras, model.images.size());
  EXPECT_LT(a.sim_rmse, 0.03);
  EXPECT_NEAR(a.sim_scale, 1, 0.05);
  // colmap's own layout, sparse/0/: kept without --force, and never replaced by its own import.
  const std::string q = Copy(stereo_, "q");
  fs::create_directories(q + "/sparse");
  fs::copy(out + "/0", q + "/sparse/0", fs::copy_options::recursive);
  r = RunCommand(Stage("benthic-sfm", q));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not empty"), std::string::npos) << r.err;
  r = RunCommand(Stage("benthic-sfm", q, "--force --import-colmap " + Quote(q + "/sparse/0")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("move the COLMAP model out of it"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(q + "/sparse/0/images.bin"));
}

TEST_F(SfmCli, BadInputIsRefusedAndNothingWritten) {
  // No matches: features only.
  const std::string none = scratch_ / "none";
  fs::copy(stereo_, none, fs::copy_options::recursive);
  Database::Open(DatabasePathOf(none)).Execute("DELETE FROM two_view_geometries; DELETE FROM matches;");
  CommandResult r = RunCommand(Stage("benthic-sfm", none));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no verified matches"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("database.db"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(none + "/sparse"));
  // Inputs are checked before the run is recorded: no sfm row at all.
  for (const StageRunRow& run : Database::Open(DatabasePathOf(none)).ReadStageRuns()) {
    EXPECT_NE(run.stage, "sfm") << run.outcome << ": " << run.message;
  }
  // A single frame.
  const std::string one = scratch_ / "one";
  for (const std::string side : {"left", "right"}) {
    fs::create_directories(scratch_ / ("single/" + side));
    fs::copy_file(survey_ + "/" + side + "/0003.png", scratch_ / ("single/" + side + "/0003.png"));
  }
  RunOk(Quote(Tool("benthic-init")) + " --progress none --project " + Quote(one) + " --left " +
      Quote(scratch_ / "single/left") + " --right " + Quote(scratch_ / "single/right") +
      " --calibration " + Quote(survey_ + "/calibration.yaml"));
  RunOk(Stage("benthic-features", one));
  RunOk(Stage("benthic-match", one));
  r = RunCommand(Stage("benthic-sfm", one));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("at least two frames"), std::string::npos) << r.err;
  // A mono project asked for stereo.
  const std::string mono = scratch_ / "mono-project";
  RunOk(Quote(Tool("benthic-init")) + " --progress none --project " + Quote(mono) + " --images " +
      Quote(survey_ + "/left"));
  r = RunCommand(Stage("benthic-sfm", mono, "--mode stereo"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("needs a stereo project"), std::string::npos) << r.err;
  // Bad option values: each refused, naming its option.
  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--global-growth", "0.5"},
           {"--interim-tolerance", "0"},
           {"--interim-tolerance", "nan"},
           {"--ba-scale-sigma", "-1"},
           {"--self-calibration-frames", "1"},
           {"--self-calibration-points", "-1"},
           {"--check-tolerance", "0"}}) {
    r = RunCommand(Stage("benthic-sfm", none, option + " " + value));
    EXPECT_EQ(r.exit_code, 2) << option << " " << value;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  }
  // A missing COLMAP model.
  r = RunCommand(Stage("benthic-sfm", none, "--import-colmap " + Quote(scratch_ / "nowhere")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(none + "/sparse"));
  for (const StageRunRow& run : Database::Open(DatabasePathOf(none)).ReadStageRuns()) {
    EXPECT_NE(run.stage, "sfm") << run.outcome << ": " << run.message;
  }
}

}  // namespace
}  // namespace benthic
