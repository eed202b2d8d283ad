#include "benthic/water/water.h"

#include <gtest/gtest.h>

#include <cmath>

#include "benthic/core/error.h"

namespace benthic {
namespace {

TEST(Water, PureWaterDefaults) {
  const WaterProperties w = WaterPreset("pure");
  EXPECT_DOUBLE_EQ(w.attenuation[0], 0.350);
  EXPECT_DOUBLE_EQ(w.attenuation[1], 0.036);
  EXPECT_DOUBLE_EQ(w.attenuation[2], 0.015);
  const Rgb t = Transmission(w, 2.0);
  EXPECT_DOUBLE_EQ(t[0], std::exp(-0.7));
  EXPECT_DOUBLE_EQ(t[2], std::exp(-0.03));
  // Red is lost first.
  EXPECT_LT(t[0], t[1]);
  EXPECT_LT(t[1], t[2]);
}

TEST(Water, BackscatterGrowsToTheVeilingLight) {
  const WaterProperties w = WaterPreset("turbid");
  EXPECT_EQ(Backscatter(w, 0.0), (Rgb{0, 0, 0}));
  const Rgb far = Backscatter(w, 1000.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(far[c], w.backscatter[c], 1e-12);
  const Rgb one = Backscatter(w, 1.0);
  EXPECT_DOUBLE_EQ(one[1], 0.070 * (1 - std::exp(-0.45)));
}

TEST(Water, InverseUndoesForwardForEveryPreset) {
  for (const auto& name : WaterPresetNames()) {
    const WaterProperties w = WaterPreset(name);
    for (double d : {0.0, 0.5, 1.7, 4.0}) {
      const Rgb surface{0.31, 0.52, 0.07};
      const Rgb back = SurfaceFromObserved(w, ObservedFromSurface(w, surface, d), d);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], surface[c], 1e-12) << name << " " << d;
    }
  }
}

TEST(Water, ForwardModelByHand) {
  WaterProperties w;
  w.name = "test";
  w.attenuation = {1.0, 0.5, 0.25};
  w.backscatter = {0.1, 0.2, 0.3};
  w.backscatter_coefficient = {2.0, 2.0, 2.0};
  const Rgb observed = ObservedFromSurface(w, {1.0, 1.0, 1.0}, 1.0);
  EXPECT_DOUBLE_EQ(observed[0], std::exp(-1.0) + 0.1 * (1 - std::exp(-2.0)));
  EXPECT_DOUBLE_EQ(observed[2], std::exp(-0.25) + 0.3 * (1 - std::exp(-2.0)));
}

TEST(Water, BadInput) {
  EXPECT_THROW(WaterPreset("swamp"), BadInput);
  WaterProperties w;
  w.name = "x";
  w.attenuation[1] = -0.1;
  try {
    w.Check("scene.yaml");
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("scene.yaml"), std::string::npos);
  }
  w.attenuation[1] = std::nan("");
  EXPECT_THROW(w.Check("x"), BadInput);
}

}  // namespace
}  // namespace benthic
