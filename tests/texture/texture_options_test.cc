// benthic-texture's options that a registration cannot check: the R,G,B lists, the lights, and
// what --water model makes of them.
#include <gtest/gtest.h>

#include "benthic/texture/texture.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::BadInputMessage;

TEST(TextureOptions, ModelWaterTakesThePresetScaledByTheExposureOrTheGivenValues) {
  TextureOptions o;
  o.water = "model";
  o.water_type = "turbid";
  o.exposure = 2;
  const WaterCompensation preset = ModelWater(o);
  EXPECT_EQ(preset.mode, "model");
  EXPECT_EQ(preset.attenuation, WaterPreset("turbid").attenuation);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(preset.veiling[c], 2 * WaterPreset("turbid").backscatter[c]);
  o.attenuation = "0.3, 0.05,0.02";
  o.veiling_light = "0.01,0.02,0.03";
  o.Check();
  const WaterCompensation given = ModelWater(o);
  EXPECT_EQ(given.attenuation, (Rgb{0.3, 0.05, 0.02}));
  EXPECT_EQ(given.veiling, (Rgb{0.01, 0.02, 0.03}));
}

TEST(TextureOptions, LightsAreParsedInTheRigFrame) {
  TextureOptions o;
  EXPECT_TRUE(o.Lights().positions.empty());
  o.lights = "-0.25,0,0;0.5,0,0.1";
  o.light_beam_exponent = 5;
  const RigLights lights = o.Lights();
  ASSERT_EQ(lights.positions.size(), 2u);
  EXPECT_EQ(lights.positions[1], Eigen::Vector3d(0.5, 0, 0.1));
  EXPECT_EQ(lights.beam_exponent, 5);
}

TEST(TextureOptions, MalformedListsAreBadInputNamingTheOption) {
  for (const auto& [field, text, option] :
       std::vector<std::tuple<std::string TextureOptions::*, std::string, std::string>>{
           {&TextureOptions::attenuation, "0.3,0.1", "--attenuation"},
           {&TextureOptions::attenuation, "0.3,nan,0.1", "--attenuation"},
           {&TextureOptions::attenuation, "0.3,-0.1,0.1", "--attenuation"},
           {&TextureOptions::veiling_light, "a,b,c", "--veiling-light"},
           {&TextureOptions::lights, "0,0,0;1,2", "--lights"},
           {&TextureOptions::lights, "0,0,inf", "--lights"}}) {
    TextureOptions o;
    o.*field = text;
    EXPECT_NE(BadInputMessage([&] { o.Check(); }).find(option + " " + text), std::string::npos)
        << text;
  }
}

}  // namespace
}  // namespace benthic
