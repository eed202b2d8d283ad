// The water fit on observations made by the model itself (water_compensation.h's forward
// model): the attenuation, the veiling light and the falloff it was made with come back; and the
// inversion of one texel undoes the forward model exactly.
#include "benthic/texture/water_fit.h"

#include "benthic/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace benthic {
namespace {

constexpr int kWidth = 400, kHeight = 300;

DenseView ViewWithCamera(int camera) {
  DenseView v;
  v.source_camera.camera_id = CameraId(camera + 1);
  v.source_camera.width = kWidth;
  v.source_camera.height = kHeight;
  return v;
}

// A falloff like a pair of lights beside a camera: darker towards the corners, brighter right.
Falloff TrueFalloff(int degree) {
  Falloff f{kWidth, kHeight, degree, std::vector<double>(FalloffTermCount(degree), 0.0), 0};
  f.coefficients[0] = 0.15;   // u
  f.coefficients[2] = -0.35;  // u^2
  f.coefficients[4] = -0.25;  // v^2
  return f;
}

// Faces with random reflectances, each seen by 8 views at ranges 1.2 to 2.4 m from random
// image positions, observed through the model (with 1 % noise when asked).
FaceObservations Observe(const WaterCompensation& water, const Falloff& falloff, double noise,
                         std::vector<DenseView>* views) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> normal(0, 1);
  *views = {ViewWithCamera(0)};
  FaceObservations obs;
  obs.faces.resize(400);
  for (int f = 0; f < 400; ++f) {
    obs.fit_faces.push_back(f);
    const Eigen::Vector3d rho(0.1 + 0.5 * u01(random), 0.1 + 0.5 * u01(random), 0.1 + 0.5 * u01(random));
    for (int k = 0; k < 8; ++k) {
      FaceObservation o;
      o.view = 0;
      o.range = static_cast<float>(1.2 + 1.2 * u01(random));
      o.cos_incidence = static_cast<float>(0.5 + 0.5 * u01(random));
      o.cos_axis = static_cast<float>(0.8 + 0.2 * u01(random));
      o.pixel = Eigen::Vector2f(static_cast<float>(kWidth * u01(random)), static_cast<float>(kHeight * u01(random)));
      const double d = o.range;
      const double lights = falloff.Gain(o.pixel.cast<double>()) * o.cos_incidence / (d * d);
      for (int c = 0; c < 3; ++c) {
        const double value = rho[c] * lights * std::exp(-2 * water.attenuation[c] * d) +
                             std::pow(o.cos_axis, 4) * water.veiling[c] *
                                 (1 - std::exp(-water.attenuation[c] * d));
        o.colour[c] = static_cast<float>(value * (1 + noise * normal(random)));
      }
      obs.faces[f].push_back(o);
    }
  }
  return obs;
}

WaterCompensation Turbid() {
  WaterCompensation w;
  w.mode = "estimate";
  w.attenuation = {0.80, 0.45, 0.55};
  w.veiling = {0.010, 0.030, 0.025};
  return w;
}

TEST(WaterFit, RecoversTheAttenuationVeilAndFalloffOfExactObservations) {
  const WaterCompensation truth = Turbid();
  std::vector<DenseView> views;
  const FaceObservations obs = Observe(truth, TrueFalloff(2), 0, &views);
  WaterCompensation start;
  start.mode = "estimate";
  WaterFitOptions o;
  o.falloff_degree = 2;
  const WaterFit fit = FitWater(obs, views, start, o);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.water.attenuation[c], truth.attenuation[c], 0.01 * truth.attenuation[c]) << c;
    EXPECT_NEAR(fit.water.veiling[c], truth.veiling[c], 0.03 * truth.veiling[c]) << c;
  }
  ASSERT_EQ(fit.falloff.size(), 1u);
  const Falloff f = TrueFalloff(2);
  for (std::size_t k = 0; k < f.coefficients.size(); ++k) {
    EXPECT_NEAR(fit.falloff[0].coefficients[k], f.coefficients[k], 0.01) << k;
  }
}

TEST(WaterFit, RecoversThePureWatersRedAttenuationThroughNoise) {
  WaterCompensation truth;
  truth.attenuation = {0.350, 0.036, 0.015};
  truth.veiling = {0.002, 0.010, 0.016};
  std::vector<DenseView> views;
  const FaceObservations obs = Observe(truth, TrueFalloff(4), 0.01, &views);
  WaterCompensation start;
  start.mode = "estimate";
  const WaterFit fit = FitWater(obs, views, start, WaterFitOptions());
  std::printf("pure water through 1 %% noise: attenuation %.4f %.4f %.4f, veil %.4f %.4f %.4f\n",
              fit.water.attenuation[0], fit.water.attenuation[1], fit.water.attenuation[2],
              fit.water.veiling[0], fit.water.veiling[1], fit.water.veiling[2]);
  EXPECT_NEAR(fit.water.attenuation[0], 0.350, 0.005);  // measured 0.3498
  EXPECT_NEAR(fit.water.attenuation[1], 0.036, 0.005);
  EXPECT_NEAR(fit.water.attenuation[2], 0.015, 0.005);
}

TEST(WaterFit, WithTheWaterGivenOnlyTheFalloffIsFitted) {
  WaterCompensation truth = Turbid();
  truth.mode = "model";
  std::vector<DenseView> views;
  const FaceObservations obs = Observe(truth, TrueFalloff(2), 0, &views);
  WaterFitOptions o;
  o.falloff_degree = 2;
  o.fit_water = false;
  const WaterFit fit = FitWater(obs, views, truth, o);
  EXPECT_EQ(fit.water.attenuation, truth.attenuation);
  EXPECT_EQ(fit.water.veiling, truth.veiling);
  EXPECT_NEAR(fit.falloff[0].coefficients[2], -0.35, 1e-3);
}

TEST(WaterCompensation, RestoreInvertsTheForwardModel) {
  WaterCompensation w = Turbid();
  const Falloff f = TrueFalloff(2);
  TexelGeometry t{&f, {120, 80}, 1.7, 0.8, 0.9};
  const Eigen::Vector3d rho(0.3, 0.5, 0.2);
  Eigen::Vector3f observed;
  for (int c = 0; c < 3; ++c) {
    observed[c] = static_cast<float>(
        rho[c] * f.Gain(t.pixel) * t.cos_incidence / (t.range * t.range) *
            std::exp(-2 * w.attenuation[c] * t.range) +
        std::pow(t.cos_axis, 4) * w.veiling[c] * (1 - std::exp(-w.attenuation[c] * t.range)));
  }
  const Eigen::Vector3f restored = w.Restore(observed, t);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(restored[c], rho[c], 1e-5 * rho[c]);
  w.mode = "none";
  EXPECT_EQ(w.Restore(observed, t), observed);
}

TEST(WaterFit, TooFewFacesIsBadInput) {
  std::vector<DenseView> views;
  FaceObservations obs = Observe(Turbid(), TrueFalloff(2), 0, &views);
  obs.fit_faces.resize(10);
  WaterCompensation start;
  start.mode = "estimate";
  EXPECT_THROW(FitWater(obs, views, start, WaterFitOptions()), BadInput);
}

}  // namespace
}  // namespace benthic
