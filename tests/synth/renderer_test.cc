// The renderer against answers worked out by hand: rays on a plane, and the colour of a white
// plane seen through water (the attenuation model on both paths, and backscatter).
#include "benthic/synth/renderer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "benthic/camera/camera.h"

namespace benthic {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A square plane z = height, of reflectance `albedo`, 2 x 2 m around the origin, facing up.
struct Plane {
  TriangleMesh mesh;
  AlbedoMap albedo;
  Plane(double height, double reflectance) : albedo(-1.2, -1.2, 0.1, 25, 25) {
    mesh.vertices = {{-1, -1, float(height)}, {1, -1, float(height)}, {1, 1, float(height)},
                     {-1, 1, float(height)}};
    mesh.normals.assign(4, Eigen::Vector3f(0, 0, 1));
    mesh.faces = {{0, 1, 2}, {0, 2, 3}};
    mesh.colours.assign(4, Eigen::Vector3f::Constant(float(reflectance)));
    for (int j = 0; j < 25; ++j)
      for (int i = 0; i < 25; ++i) albedo.Set(i, j, {reflectance, reflectance, reflectance});
  }
};

// A camera 'distance' above the origin looking straight down (rig = left camera).
Rigid3d LookingDown(double distance) {
  Eigen::Matrix3d cam_from_world;
  cam_from_world << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Quaterniond q(cam_from_world);
  return {q, -(q * Eigen::Vector3d(0, 0, distance))};
}

// The ray casting itself is geometry's (tests/geometry/ray_caster_test.cc); the renderer adds
// the interpolated normal.
TEST(Renderer, CastHitsThePlaneWhereGeometrySaysWithItsNormal) {
  const Plane plane(-0.3, 0.5);
  const Renderer renderer(plane.mesh, plane.albedo);
  const Eigen::Vector3d origin(0.1, 0.2, 1.0);
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.2, -1.0).normalized();
  const auto hit = renderer.Cast(origin, d);
  ASSERT_TRUE(hit.has_value());
  const double plane_z = static_cast<float>(-0.3);  // the mesh stores floats
  EXPECT_NEAR(hit->point.z(), plane_z, 1e-12);
  EXPECT_NEAR(hit->distance, (1.0 - plane_z) / -d.z(), 1e-12);
  EXPECT_NEAR(hit->normal.z(), 1.0, 1e-12);
  EXPECT_FALSE(renderer.Cast(origin, Eigen::Vector3d(0, 0, 1)).has_value());
}

TEST(Renderer, WhitePlaneHasTheChannelRatiosOfTheWaterModel) {
  for (const std::string water : {"pure", "coastal", "turbid"}) {
    for (double d : {1.0, 2.5}) {
      SCOPED_TRACE(water + " at " + std::to_string(d) + " m");
      const Plane plane(0.0, 1.0);
      const Renderer renderer(plane.mesh, plane.albedo);
      RenderSettings s;
      s.water = WaterPreset(water);
      s.lights = {{{0.0, 0.0, 0.0}, {0, 0, 1}, 1.0, 2.0}};  // at the camera, along its axis
      s.noise = false;
      s.vignetting = false;
      s.shadows = false;
      s.sensor.gamma = 1.0;
      s.exposure = 1.0;
      const Camera camera = CameraFromOpenCv(
          (Eigen::Matrix3d() << 100, 0, 10.5, 0, 100, 10.5, 0, 0, 1).finished(), {}, 22, 22);
      const Rigid3d pose = LookingDown(d);
      const RenderedView view =
          renderer.Render(camera, RayGrid(camera), pose, pose, s, 0, true);
      // The centre pixel looks straight down: light and view paths are both d long, the
      // surface faces the light (cos = 1), and the beam is on its axis.
      const std::size_t centre = (11 * 22 + 11) * 3;
      const Rgb t = Transmission(s.water, d), b = Backscatter(s.water, d);
      Rgb expected;
      for (int c = 0; c < 3; ++c) expected[c] = 1.0 / kPi / (d * d) * t[c] * t[c] + b[c];
      // The 4 samples spread over the pixel see slightly longer paths: well under 1%.
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(view.linear[centre + c] / expected[c], 1.0, 0.01) << "channel " << c;
      }
      const double ratio_rg = view.linear[centre] / view.linear[centre + 1];
      EXPECT_NEAR(ratio_rg / (expected[0] / expected[1]), 1.0, 0.01);
      EXPECT_NEAR(view.depth[11 * 22 + 11], d, 1e-6);
      // Red is lost faster than green and blue in every preset but turbid's blue.
      EXPECT_LT(view.linear[centre], view.linear[centre + 1]);
    }
  }
}

TEST(Renderer, ExposureMakesTheNominalSurfaceTheTargetSignal) {
  const Plane plane(0.0, 0.5);
  const Renderer renderer(plane.mesh, plane.albedo);
  RenderSettings s;
  s.lights = {{{-0.2, 0, 0}, {0, 0, 1}, 1.0, 5.0}, {{0.3, 0, 0}, {0, 0, 1}, 1.0, 5.0}};
  s.noise = false;
  s.vignetting = false;
  s.water.backscatter = {0, 0, 0};
  s.exposure = ExposureFor(s, 1.5, 0.5, 0.45);
  Camera camera = CameraFromOpenCv(
      (Eigen::Matrix3d() << 100, 0, 10.5, 0, 100, 10.5, 0, 0, 1).finished(), {}, 22, 22);
  // The rig centre (between the lights, at x = 0.05 m in the rig) straight above the origin.
  const Rigid3d pose = LookingDown(1.5);
  const Rigid3d shifted{pose.rotation, pose.translation - Eigen::Vector3d(0.05, 0, 0)};
  const RenderedView view = renderer.Render(camera, RayGrid(camera), shifted, shifted, s, 0, false);
  // The pixel looking at the point below the rig centre.
  const Eigen::Vector2d pixel = ImageFromCamera(camera, shifted * Eigen::Vector3d(0, 0, 0));
  const std::size_t p = (static_cast<int>(pixel.y()) * 22 + static_cast<int>(pixel.x())) * 3;
  EXPECT_NEAR(view.linear[p + 1], 0.45, 0.01);
}

// The noise tests: a linear sensor of 1000 electrons full well, no vignetting, one light at the
// camera, exposed so that the plane below (albedo 0.5, 1 m away) gives signal 0.5.
RenderSettings NoiseSettings(double read_noise_e, WaterProperties water = WaterPreset("pure")) {
  RenderSettings s;
  s.water = water;
  s.lights = {{{0, 0, 0}, {0, 0, 1}, 1.0, 0.0}};
  s.sensor.full_well_e = 1000;
  s.sensor.read_noise_e = read_noise_e;
  s.sensor.gamma = 1.0;
  s.vignetting = false;
  s.exposure = ExposureFor(s, 1.0, 0.5, 0.5);
  return s;
}

// A square camera of `size` pixels, f = 2000 px, principal point at the centre.
Camera SquareCamera(int size) {
  const double c = 0.5 * size - 0.5;
  return CameraFromOpenCv((Eigen::Matrix3d() << 2000, 0, c, 0, 2000, c, 0, 0, 1).finished(), {},
                          size, size);
}

TEST(Renderer, NoiseIsDeterministicAndOfTheRightSize) {
  const Plane plane(0.0, 0.5);
  const Renderer renderer(plane.mesh, plane.albedo);
  const RenderSettings s = NoiseSettings(0);
  const Camera camera = SquareCamera(64);
  const Rigid3d pose = LookingDown(1.0);
  const RayGrid rays(camera);
  const RenderedView a = renderer.Render(camera, rays, pose, pose, s, 3, false);
  const RenderedView b = renderer.Render(camera, rays, pose, pose, s, 3, false);
  EXPECT_EQ(a.rgb, b.rgb);
  const RenderedView other = renderer.Render(camera, rays, pose, pose, s, 4, false);
  EXPECT_NE(a.rgb, other.rgb);
  // Photon noise at 500 electrons: std 0.0224 of full scale, i.e. about 5.7 grey levels.
  double sum = 0, sum2 = 0;
  const std::size_t n = a.rgb.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = a.rgb[3 * i + 1] - 255.0 * a.linear[3 * i + 1];
    sum += v;
    sum2 += v * v;
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 255.0 * std::sqrt(500.0) / 1000.0, 0.6);
}

TEST(Renderer, PhotonAndReadNoiseAddUpAndChannelsAreIndependent) {
  const Plane plane(0.0, 0.5);
  const Renderer renderer(plane.mesh, plane.albedo);
  WaterProperties clear = WaterPreset("pure");
  clear.attenuation = {0, 0, 0};  // the same signal in every channel
  clear.backscatter_coefficient = {0, 0, 0};
  const RenderSettings s = NoiseSettings(15, clear);
  const Camera camera = SquareCamera(128);
  const Rigid3d pose = LookingDown(1.0);
  const RenderedView view = renderer.Render(camera, RayGrid(camera), pose, pose, s, 3, false);
  // Each pixel's deviation from its noise-free value, in units of the predicted standard
  // deviation sqrt(electrons + read noise^2) / full well.
  const std::size_t n = view.rgb.size() / 3;
  std::vector<std::array<double, 3>> z(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const double linear = view.linear[3 * i + c];
      const double sd = 255.0 * std::sqrt(linear * 1000 + 15.0 * 15.0) / 1000;
      z[i][c] = (view.rgb[3 * i + c] - 255.0 * linear) / sd;
    }
  }
  const auto moment = [&](int a, int b) {
    double sum = 0;
    for (const auto& v : z) sum += (a < 0 ? 1.0 : v[a]) * v[b];
    return sum / n;
  };
  for (int c = 0; c < 3; ++c) {
    SCOPED_TRACE(c);
    EXPECT_NEAR(moment(-1, c), 0.0, 0.05);        // mean
    EXPECT_NEAR(std::sqrt(moment(c, c)), 1.0, 0.04);  // photon noise alone would give 0.83
  }
  // Channels 0 and 1 share a polar-method pair, 1 and 2 do not: none correlated.
  EXPECT_NEAR(moment(0, 1), 0.0, 0.06);
  EXPECT_NEAR(moment(1, 2), 0.0, 0.06);
  EXPECT_NEAR(moment(0, 2), 0.0, 0.06);
}

}  // namespace
}  // namespace benthic
