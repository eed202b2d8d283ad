// The water fit on observations made by the model itself (water_compensation.h's forward
// model): the attenuation, the veiling light and the falloff it was made with come back; and the
// inversion of one texel undoes the forward model exactly.
#include "benthic/texture/water_fit.h"

#include "benthic/core/error.h"
#include "plane_views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace benthic {
namespace {

constexpr int kWidth = 400, kHeight = 300;
constexpr double kFocal = 300;

DenseView DownCamera(const Eigen::Vector3d& centre) {
  return testing::DownView(0, centre, kWidth, kHeight, kFocal);
}

// A falloff like a pair of lights beside a camera: darker towards the corners, brighter right.
Falloff TrueFalloff(int degree) {
  Falloff f{kWidth, kHeight, degree, std::vector<double>(FalloffTermCount(degree), 0.0), 0};
  f.coefficients[0] = 0.15;   // u
  f.coefficients[2] = -0.35;  // u^2
  f.coefficients[4] = -0.25;  // v^2
  return f;
}

// Faces of random reflectances on bumps of a floor (heights 0 to 0.4 m, tilted up to 25
// degrees), each seen by the cameras of a survey at 1.2 to 2.4 m that see it, observed through
// the model (1 % noise when asked), with `lights` (per view; empty: at the camera).
struct Survey {
  FaceGeometry geometry;
  std::vector<DenseView> views;
  FaceObservations obs;
};

Survey Observe(const WaterCompensation& water, const Falloff& falloff, double noise,
               const RigLights& rig_lights = {}, int faces = 400) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> normal(0, 1);
  Survey s;
  for (int k = 0; k < 24; ++k) {
    s.views.push_back(DownCamera({0.25 * (k % 12), 0.4 * (k / 12), 1.2 + 1.2 * u01(random)}));
  }
  std::vector<ViewLights> lights;
  for (const DenseView& v : s.views) lights.push_back(LightsOfView(rig_lights, v.cam_from_world.Inverse()));
  s.obs.faces.resize(faces);
  for (int f = 0; f < faces; ++f) {
    const Eigen::Vector3d p(2.75 * u01(random), 0.4 * u01(random), 0.4 * u01(random));
    const double tilt = 0.45 * u01(random), turn = 6.3 * u01(random);
    const Eigen::Vector3d n(std::sin(tilt) * std::cos(turn), std::sin(tilt) * std::sin(turn), std::cos(tilt));
    s.geometry.centroids.push_back(p);
    s.geometry.normals.push_back(n);
    s.geometry.areas.push_back(1e-4);
    s.obs.fit_faces.push_back(f);
    const Eigen::Vector3d rho(0.1 + 0.5 * u01(random), 0.1 + 0.5 * u01(random), 0.1 + 0.5 * u01(random));
    for (std::size_t v = 0; v < s.views.size(); ++v) {
      const Eigen::Vector3d x = s.views[v].cam_from_world * p;
      const Eigen::Vector2d pixel = ImageFromCamera(s.views[v].source_camera, x);
      if (pixel.x() < 0 || pixel.y() < 0 || pixel.x() > kWidth || pixel.y() > kHeight) continue;
      FaceObservation o;
      o.view = static_cast<int>(v);
      o.range = static_cast<float>(x.norm());
      o.cos_axis = static_cast<float>(x.z() / x.norm());
      o.pixel = pixel.cast<float>();
      const LightPaths paths = LightPathsAt(rig_lights.positions.empty() ? ViewLights() : lights[v],
                                            CentreOf(s.views[v].cam_from_world), p, n);
      for (int c = 0; c < 3; ++c) {
        const double value =
            std::pow(o.cos_axis, 4) *
            (rho[c] * falloff.Gain(pixel) * LightTerm(paths, water.attenuation[c], o.range) +
             water.veiling[c] * (1 - std::exp(-water.attenuation[c] * o.range)));
        o.colour[c] = static_cast<float>(value * (1 + noise * normal(random)));
      }
      s.obs.faces[f].push_back(o);
    }
  }
  return s;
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
  const Survey s = Observe(truth, TrueFalloff(2), 0);
  WaterCompensation start;
  start.mode = "estimate";
  WaterFitOptions o;
  o.falloff_degree = 2;
  const WaterFit fit = FitWater(s.obs, s.geometry, s.views, {}, start, o);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.water.attenuation[c], truth.attenuation[c], 0.01 * truth.attenuation[c]) << c;
    EXPECT_NEAR(fit.water.veiling[c], truth.veiling[c], 0.03 * truth.veiling[c]) << c;
  }
  ASSERT_EQ(fit.falloff.size(), s.views.size());
  const Falloff f = TrueFalloff(2);
  for (std::size_t k = 0; k < f.coefficients.size(); ++k) {
    EXPECT_NEAR(fit.falloff[0].coefficients[k], f.coefficients[k], 0.01) << k;
  }
}

TEST(WaterFit, RecoversThePureWatersRedAttenuationThroughNoise) {
  WaterCompensation truth;
  truth.attenuation = {0.350, 0.036, 0.015};
  truth.veiling = {0.002, 0.010, 0.016};
  const Survey s = Observe(truth, TrueFalloff(4), 0.01);
  WaterCompensation start;
  start.mode = "estimate";
  const WaterFit fit = FitWater(s.obs, s.geometry, s.views, {}, start, WaterFitOptions());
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
  const Survey s = Observe(truth, TrueFalloff(2), 0);
  WaterFitOptions o;
  o.falloff_degree = 2;
  o.fit_water = false;
  const WaterFit fit = FitWater(s.obs, s.geometry, s.views, {}, truth, o);
  EXPECT_EQ(fit.water.attenuation, truth.attenuation);
  EXPECT_EQ(fit.water.veiling, truth.veiling);
  EXPECT_NEAR(fit.falloff[0].coefficients[2], -0.35, 1e-3);
}

TEST(WaterCompensation, RestoreInvertsTheForwardModel) {
  WaterCompensation w = Turbid();
  const Falloff f = TrueFalloff(2);
  TexelGeometry t;
  t.falloff = &f;
  t.pixel = {120, 80};
  t.range = 1.7;
  t.cos_axis = 0.9;
  // Two lights: 0.3 and 0.1 of irradiance, 1.75 and 1.9 m away.
  t.lights.count = 2;
  t.lights.irradiance = {0.3, 0.1};
  t.lights.distance = {1.75, 1.9};
  const Eigen::Vector3d rho(0.3, 0.5, 0.2);
  Eigen::Vector3f observed;
  for (int c = 0; c < 3; ++c) {
    const double eta = w.attenuation[c];
    observed[c] = static_cast<float>(
        std::pow(t.cos_axis, 4) *
        (rho[c] * f.Gain(t.pixel) *
             (0.3 * std::exp(-eta * (1.7 + 1.75)) + 0.1 * std::exp(-eta * (1.7 + 1.9))) +
         w.veiling[c] * (1 - std::exp(-eta * t.range))));
  }
  const Eigen::Vector3f restored = w.Restore(observed, t);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(restored[c], rho[c], 1e-5 * rho[c]);
  w.mode = "none";
  EXPECT_EQ(w.Restore(observed, t), observed);
}

TEST(WaterFit, TooFewFacesIsBadInput) {
  Survey s = Observe(Turbid(), TrueFalloff(2), 0);
  s.obs.fit_faces.resize(10);
  WaterCompensation start;
  start.mode = "estimate";
  EXPECT_THROW(FitWater(s.obs, s.geometry, s.views, {}, start, WaterFitOptions()), BadInput);
}

TEST(WaterFit, LightsAwayFromTheCameraNeedTheirOwnPaths) {
  // benthic-synth's high-end rig: lights 0.25 m left and 0.5 m right of the left camera, beams
  // cos^5 off the axis.
  WaterCompensation truth;
  truth.attenuation = {0.350, 0.036, 0.015};
  RigLights rig;
  rig.positions = {{-0.25, 0, 0}, {0.5, 0, 0}};
  rig.beam_exponent = 5;
  const Survey s = Observe(truth, TrueFalloff(2), 0, rig, 200);
  std::vector<ViewLights> lights;
  for (const DenseView& v : s.views) lights.push_back(LightsOfView(rig, v.cam_from_world.Inverse()));
  WaterCompensation start;
  start.mode = "estimate";
  WaterFitOptions o;
  o.falloff_degree = 2;
  const WaterFit with = FitWater(s.obs, s.geometry, s.views, lights, start, o);
  EXPECT_NEAR(with.water.attenuation[0], 0.350, 0.005);
  EXPECT_NEAR(with.water.attenuation[1], 0.036, 0.005);
  const WaterFit without = FitWater(s.obs, s.geometry, s.views, {}, start, o);
  std::printf("lights beside the camera, fitted as if at it: red %.3f, green %.3f (true 0.350, "
              "0.036)\n", without.water.attenuation[0], without.water.attenuation[1]);
  EXPECT_GT(std::abs(without.water.attenuation[0] - 0.350), 0.02);
}

}  // namespace
}  // namespace benthic
