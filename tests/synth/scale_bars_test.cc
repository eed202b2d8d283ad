// benthic-synth's scale bars, checked through the survey's files against exact answers: the
// recorded ends lie on gt/mesh.ply, the bar's length is their distance, every observation is
// the end's projection in that image's true camera (gt/poses.txt, gt/true_calibration.yaml),
// the noise option moves the observations and nothing else, and bad options are refused.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "benthic/camera/calibration.h"
#include "benthic/core/error.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/model/poses_file.h"
#include "benthic/synth/synth.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using testing::ScratchDir;

void Generate(const std::string& out, int bars, double noise = 0, const std::string& port = "none",
              const std::string& scene = "tank", int frames = 4) {
  SynthOptions o;
  o.scene = scene;
  o.rig = "highend";
  o.out = out;
  o.frames = frames;
  o.scale = 0.1;
  o.scale_bars = bars;
  o.scale_bar_noise = noise;
  o.port = port;
  o.Check();
  CommonOptions common;
  common.uses_project = false;
  ToolContext context{common, NoProgress(), RunInfo{"synth", "", "{}"}};
  GenerateSurvey(o, context);
}

class ScaleBars : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    Generate(*dir_ / "bars", 2);
    Generate(*dir_ / "noisy", 2, 0.5);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string Path(const std::string& survey, const std::string& name) {
    return *dir_ / (survey + "/" + name);
  }
  static ScratchDir* dir_;
};
ScratchDir* ScaleBars::dir_ = nullptr;

Eigen::Vector3d Point(const YAML::Node& node) {
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

// The height of the mesh's triangle under (x, y): the plane through its three vertices.
std::optional<double> MeshHeightAt(const TriangleMesh& mesh, double x, double y) {
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const Eigen::Vector2d p(x, y);
    Eigen::Matrix2d m;
    m << (b - a).head<2>(), (c - a).head<2>();
    const Eigen::Vector2d w = m.inverse() * (p - a.head<2>());
    if (w.minCoeff() < -1e-12 || w.sum() > 1 + 1e-12) continue;
    return a.z() + w.x() * (b.z() - a.z()) + w.y() * (c.z() - a.z());
  }
  return std::nullopt;
}

TEST_F(ScaleBars, EndsLieOnTheMeshAndTheLengthIsTheirDistance) {
  const YAML::Node truth = YAML::LoadFile(Path("bars", "gt/scale_bars.yaml"));
  EXPECT_EQ(truth["format"].as<std::string>(), "benthic-synth-scale-bars");
  ASSERT_EQ(truth["bars"].size(), 2u);
  const TriangleMesh mesh = ReadMeshPly(Path("bars", "gt/mesh.ply"));
  for (const YAML::Node& bar : truth["bars"]) {
    const Eigen::Vector3d a = Point(bar["a"]), b = Point(bar["b"]);
    EXPECT_NEAR(bar["length_m"].as<double>(), (b - a).norm(), 1e-15);
    EXPECT_NEAR((b - a).norm(), 0.6, 0.01);  // the tank's bars
    for (const Eigen::Vector3d& end : {a, b}) {
      const std::optional<double> z = MeshHeightAt(mesh, end.x(), end.y());
      ASSERT_TRUE(z) << end.transpose();
      EXPECT_NEAR(end.z(), *z, 1e-10);  // the ray caster's hit, refined in double precision
    }
  }
}

TEST_F(ScaleBars, ObservationsAreTheEndsProjectionsInTheTrueCameras) {
  const YAML::Node truth = YAML::LoadFile(Path("bars", "gt/scale_bars.yaml"));
  const YAML::Node user = YAML::LoadFile(Path("bars", "scale_bars.yaml"));
  EXPECT_EQ(user["format"].as<std::string>(), "benthic-scale-bars");
  EXPECT_EQ(user["version"].as<int>(), 1);
  const StereoRig rig = ReadStereoCalibration({Path("bars", "gt/true_calibration.yaml")}, "m");
  const std::vector<Rigid3d> poses = ReadSynthPoses(Path("bars", "gt/poses.txt"));
  ASSERT_EQ(user["bars"].size(), truth["bars"].size());
  for (std::size_t k = 0; k < truth["bars"].size(); ++k) {
    const YAML::Node t = truth["bars"][k], u = user["bars"][k];
    EXPECT_EQ(u["id"].as<std::string>(), t["id"].as<std::string>());
    EXPECT_EQ(u["length_m"].as<double>(), t["length_m"].as<double>());
    for (const std::string end : {"a", "b"}) {
      ASSERT_GE(u[end].size(), 2u);
      EXPECT_EQ(u[end].size(), t["images_" + end].as<std::size_t>());
      for (const YAML::Node& o : u[end]) {
        const std::string image = o["image"].as<std::string>();
        const bool left = image.rfind("left/", 0) == 0;
        ASSERT_TRUE(left || image.rfind("right/", 0) == 0) << image;
        EXPECT_TRUE(fs::exists(Path("bars", image))) << image;
        const int frame = std::stoi(fs::path(image).stem().string());
        const Rigid3d cam_from_world = left ? poses.at(frame) : rig.right_from_left * poses.at(frame);
        const Eigen::Vector2d pixel =
            ImageFromCamera(left ? rig.left : rig.right, cam_from_world * Point(t[end]));
        EXPECT_NEAR(o["x"].as<double>(), pixel.x(), 1e-9) << image;
        EXPECT_NEAR(o["y"].as<double>(), pixel.y(), 1e-9) << image;
      }
    }
  }
}

TEST_F(ScaleBars, NoiseMovesTheObservationsOnly) {
  const YAML::Node exact = YAML::LoadFile(Path("bars", "scale_bars.yaml"));
  const YAML::Node noisy = YAML::LoadFile(Path("noisy", "scale_bars.yaml"));
  EXPECT_EQ(noisy["sigma_px"].as<double>(), 0.5);
  EXPECT_EQ(testing::ReadTextFile(Path("bars", "gt/scale_bars.yaml")),
            testing::ReadTextFile(Path("noisy", "gt/scale_bars.yaml")));
  double sum2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < exact["bars"].size(); ++k) {
    for (const std::string end : {"a", "b"}) {
      const YAML::Node e = exact["bars"][k][end], o = noisy["bars"][k][end];
      ASSERT_EQ(e.size(), o.size());
      for (std::size_t i = 0; i < e.size(); ++i) {
        EXPECT_EQ(e[i]["image"].as<std::string>(), o[i]["image"].as<std::string>());
        for (const char* c : {"x", "y"}) {
          const double d = o[i][c].as<double>() - e[i][c].as<double>();
          EXPECT_NE(d, 0.0);
          EXPECT_LT(std::abs(d), 5 * 0.5);
          sum2 += d * d;
          ++n;
        }
      }
    }
  }
  EXPECT_GT(std::sqrt(sum2 / n), 0.15);
  EXPECT_LT(std::sqrt(sum2 / n), 1.0);
}

TEST(ScaleBarsOptions, NoneWritesNoFilesAndBadOptionsAreRefused) {
  ScratchDir dir;
  Generate(dir / "none", 0, 0, "none", "plane", 2);
  EXPECT_FALSE(fs::exists(dir / "none/scale_bars.yaml"));
  EXPECT_FALSE(fs::exists(dir / "none/gt/scale_bars.yaml"));
  EXPECT_EQ(testing::ReadTextFile(dir / "none/scene.yaml").find("scale_bar"), std::string::npos);
  EXPECT_NE(testing::BadInputMessage([&] { Generate(dir / "port", 1, 0, "flat"); })
                .find("--scale-bars"),
            std::string::npos);
  // Two frames of the plane see one 0.5 m bar's ends twice each, not two bars'.
  EXPECT_NE(testing::BadInputMessage([&] { Generate(dir / "many", 2, 0, "none", "plane", 2); })
                .find("--scale-bars 2: only 1 bar"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "many"));
}

}  // namespace
}  // namespace benthic
