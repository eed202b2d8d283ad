// Scale bars on a tiny exact model: a known scale error is recovered exactly (two bars, one
// bar), a wrong bar is named, unregistered images are skipped, and every kind of bad file is
// refused naming the file and the bar.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "benthic/core/error.h"
#include "benthic/sfm/scale_bars.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::ScratchDir;

Camera TestCamera(CameraId id, double fx) {
  Camera c;
  c.camera_id = id;
  c.width = 800;
  c.height = 600;
  c.params = {fx, fx + 2, 400.5, 300.5, -0.05, 0.01, 0.0005, -0.0003};
  return c;
}

// A stereo rig 1.6 m above z = 0 looking down, four frames 0.2 m apart along x; the world and
// every camera scaled by `scale` (1: the truth).
struct World {
  Reconstruction model;
  std::vector<std::array<Eigen::Vector3d, 2>> bars;  // true ends
};

World MakeWorld(double scale) {
  World w;
  w.model.cameras[CameraId(1)] = TestCamera(CameraId(1), 700);
  w.model.cameras[CameraId(2)] = TestCamera(CameraId(2), 705);
  const Rigid3d right_from_left(Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY())),
                                Eigen::Vector3d(-0.25, 0.002, 0.001) * scale);
  w.model.rigs[RigId(1)] = {RigId(1), CameraId(1), CameraId(2), right_from_left};
  const Eigen::Matrix3d down = Eigen::Vector3d(1, -1, -1).asDiagonal();  // camera from world
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d centre(0.2 * i, 0.0, 1.6);
    const Rigid3d rig_from_world(Eigen::Quaterniond(down), -(down * centre) * scale);
    const ImageId left(2 * i + 1), right(2 * i + 2);
    const std::string frame = "000" + std::to_string(i) + ".png";
    w.model.images[left] = {left, CameraId(1), "left/" + frame, rig_from_world, {}, {}};
    w.model.images[right] = {right, CameraId(2), "right/" + frame, right_from_left * rig_from_world, {}, {}};
    w.model.frames[FrameId(i + 1)] = {FrameId(i + 1), RigId(1), left, right, rig_from_world};
  }
  w.model.points[Point3DId(1)].xyz = Eigen::Vector3d(0.1, 0.2, 0.05) * scale;
  w.bars = {{Eigen::Vector3d(-0.1, -0.2, 0.01), Eigen::Vector3d(0.5, -0.2, 0.02)},
            {Eigen::Vector3d(0.3, -0.3, 0.0), Eigen::Vector3d(0.3, 0.4, -0.01)}};
  return w;
}

// Each end's exact projection in every image of the true world.
ScaleBars Observe(const World& truth) {
  ScaleBars bars;
  bars.path = "bars.yaml";
  bars.sigma_px = 0.25;
  for (std::size_t k = 0; k < truth.bars.size(); ++k) {
    ScaleBar bar;
    bar.id = "bar-" + std::to_string(k + 1);
    bar.length_m = (truth.bars[k][1] - truth.bars[k][0]).norm();
    for (int e = 0; e < 2; ++e) {
      for (const auto& [id, image] : truth.model.images) {
        const Eigen::Vector2d pixel = ImageFromCamera(truth.model.cameras.at(image.camera_id),
                                                      image.cam_from_world * truth.bars[k][e]);
        bar.ends[e].push_back({image.name, pixel});
      }
    }
    bars.bars.push_back(bar);
  }
  return bars;
}

TEST(ScaleBarsFit, AKnownScaleErrorIsRecoveredExactly) {
  const World truth = MakeWorld(1.0);
  World off = MakeWorld(1.01);  // the model 1 % too large, as with a baseline 1 % long
  const ScaleBars bars = Observe(truth);
  const ScaleFit fit = FitScaleBars(off.model, bars);
  EXPECT_EQ(fit.bars_used, 2);
  EXPECT_NEAR(fit.scale, 1 / 1.01, 1e-10);
  EXPECT_GT(fit.scale_sigma, 0);
  EXPECT_LT(fit.scale_sigma, 1e-3);
  for (const BarMeasurement& m : fit.bars) {
    EXPECT_TRUE(m.measured);
    EXPECT_EQ(m.images[0], 8);
    EXPECT_NEAR(m.measured_m, 1.01 * m.true_m, 1e-9);
    EXPECT_NEAR(m.residual_m, 0, 1e-9);
    EXPECT_LT(m.rms_px[0], 1e-6);
    EXPECT_FALSE(m.disagrees);
  }
  ScaleModel(fit.scale, &off.model);
  for (const auto& [id, image] : truth.model.images) {
    EXPECT_LT((CentreOf(off.model.images.at(id).cam_from_world) - CentreOf(image.cam_from_world)).norm(), 1e-9);
  }
  for (const auto& [id, frame] : truth.model.frames) {
    EXPECT_LT((off.model.frames.at(id).rig_from_world.translation - frame.rig_from_world.translation).norm(), 1e-9);
  }
  EXPECT_NEAR(off.model.rigs.at(RigId(1)).right_from_left.translation.norm(),
              truth.model.rigs.at(RigId(1)).right_from_left.translation.norm(), 1e-12);
  EXPECT_LT((off.model.points.at(Point3DId(1)).xyz - truth.model.points.at(Point3DId(1)).xyz).norm(), 1e-12);
}

TEST(ScaleBarsFit, OneBarGivesItsOwnScale) {
  ScaleBars bars = Observe(MakeWorld(1.0));
  bars.bars.resize(1);
  const ScaleFit fit = FitScaleBars(MakeWorld(0.97).model, bars);
  EXPECT_EQ(fit.bars_used, 1);
  EXPECT_NEAR(fit.scale, 1 / 0.97, 1e-10);
  EXPECT_FALSE(fit.bars[0].disagrees);
}

TEST(ScaleBarsFit, AWrongBarIsNamedAndUnregisteredImagesAreSkipped) {
  ScaleBars bars = Observe(MakeWorld(1.0));
  bars.bars[1].length_m *= 1.01;  // its true length given 1 % long
  World model = MakeWorld(1.0);
  model.model.images.erase(ImageId(1));  // left/0000.png not registered
  const ScaleFit fit = FitScaleBars(model.model, bars);
  EXPECT_EQ(fit.bars[0].images[0], 7);
  EXPECT_TRUE(fit.bars[0].disagrees || fit.bars[1].disagrees);
  EXPECT_GT(fit.scale, 1.0);
  EXPECT_LT(fit.scale, 1.01);
  // An end left with one registered image: that bar is left out; none left: a failure.
  for (int i = 2; i <= 8; ++i) {
    if (i != 8) model.model.images.erase(ImageId(i));
  }
  EXPECT_THROW(FitScaleBars(model.model, bars), std::runtime_error);
}

class ScaleBarsFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& bars, const std::string& head = "format: benthic-scale-bars\nversion: 1\n") {
    const std::string path = dir_ / "bars.yaml";
    testing::WriteTextFile(path, head + bars);
    return path;
  }
  std::string Refusal(const std::string& path) {
    return BadInputMessage([&] { ReadScaleBars(path, names_); });
  }
  static std::string Bar(const std::string& id, const std::string& length, const std::string& a,
                         const std::string& b = "left/0001.png") {
    return "  - id: " + id + "\n    length_m: " + length + "\n    a:\n      - {image: " + a +
           ", x: 10.5, y: 20}\n      - {image: right/0000.png, x: 11, y: 21}\n    b:\n"
           "      - {image: " + b + ", x: 30, y: 40}\n      - {image: right/0001.png, x: 31, y: 41}\n";
  }
  ScratchDir dir_;
  std::set<std::string> names_{"left/0000.png", "right/0000.png", "left/0001.png", "right/0001.png"};
};

TEST_F(ScaleBarsFile, AGoodFileIsRead) {
  const ScaleBars bars = ReadScaleBars(Write("sigma_px: 0.5\nbars:\n" + Bar("one", "0.6", "left/0000.png") +
                                             Bar("2", "1", "left/0000.png")), names_);
  ASSERT_EQ(bars.bars.size(), 2u);
  EXPECT_EQ(bars.sigma_px, 0.5);
  EXPECT_EQ(bars.bars[0].id, "one");
  EXPECT_EQ(bars.bars[0].length_m, 0.6);
  EXPECT_EQ(bars.bars[0].ends[0][0].image, "left/0000.png");
  EXPECT_EQ(bars.bars[0].ends[0][0].pixel, Eigen::Vector2d(10.5, 20));
  EXPECT_EQ(bars.bars[1].ends[1][1].pixel, Eigen::Vector2d(31, 41));
}

TEST_F(ScaleBarsFile, BadFilesAreRefusedNamingTheFileAndBar) {
  const std::string missing = dir_ / "nowhere.yaml";
  EXPECT_NE(Refusal(missing).find("nowhere.yaml"), std::string::npos);
  const auto refused = [&](const std::string& text, const std::string& what,
                           const std::string& head = "format: benthic-scale-bars\nversion: 1\n") {
    const std::string message = Refusal(Write(text, head));
    EXPECT_NE(message.find("bars.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << "wanted '" << what << "' in: " << message;
  };
  refused("bars: [", "not valid YAML");
  refused("bars: []\n", "not a scale-bars file", "format: other\nversion: 1\n");
  refused("bars: []\n", "a newer benthic", "format: benthic-scale-bars\nversion: 2\n");
  refused("bars: []\n", "'bars' is missing or empty");
  refused("bars:\n" + Bar("b7", "0", "left/0000.png"), "bar b7: length_m must be a positive");
  refused("bars:\n" + Bar("b7", "-0.5", "left/0000.png"), "bar b7: length_m");
  refused("bars:\n" + Bar("b7", ".nan", "left/0000.png"), "bar b7: length_m");
  refused("bars:\n" + Bar("b7", "long", "left/0000.png"), "bar b7: 'length_m' is not a number");
  refused("bars:\n" + Bar("b7", "0.6", "left/9999.png"), "bar b7, end a, image left/9999.png: no image");
  refused("bars:\n" + Bar("b7", "0.6", "right/0000.png"), "bar b7, end a, image right/0000.png: listed twice");
  refused("bars:\n" + Bar("b1", "0.6", "left/0000.png") + Bar("b1", "0.7", "left/0000.png"),
          "bar id 'b1' is used twice");
  refused("sigma_px: 0\nbars:\n" + Bar("b1", "0.6", "left/0000.png"), "sigma_px");
  refused("bars:\n  - id: b3\n    length_m: 0.6\n    a:\n      - {image: left/0000.png, x: 1, y: 2}\n"
          "    b:\n      - {image: left/0001.png, x: 1, y: 2}\n      - {image: right/0001.png, x: 1, y: 2}\n",
          "bar b3: end 'a' is seen in 1 image(s)");
  refused("bars:\n  - id: b4\n    length_m: 0.6\n    a:\n      - {image: left/0000.png, x: .nan, y: 2}\n",
          "bar b4, end a, image left/0000.png: x, y must be finite");
  refused("bars:\n  - id: b5\n    length_m: 0.6\n", "bar b5: end 'a' is missing");
}

}  // namespace
}  // namespace benthic
