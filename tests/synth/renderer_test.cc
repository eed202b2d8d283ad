// The renderer against answers worked out by hand: rays on a plane, and the colour of a white
// plane seen through water (the attenuation model on both paths, and backscatter).
#include "benthic/synth/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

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
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.albedo.assign(4, Eigen::Vector3f::Constant(float(reflectance)));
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

TEST(Renderer, CastHitsThePlaneWhereGeometrySays) {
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
  EXPECT_TRUE(renderer.Occluded(origin, d, 10.0));
  EXPECT_FALSE(renderer.Occluded(origin, d, 0.5 * hit->distance));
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

TEST(Renderer, NoiseIsDeterministicAndOfTheRightSize) {
  const Plane plane(0.0, 0.5);
  const Renderer renderer(plane.mesh, plane.albedo);
  RenderSettings s;
  s.lights = {{{0, 0, 0}, {0, 0, 1}, 1.0, 0.0}};
  s.sensor.full_well_e = 1000;
  s.sensor.read_noise_e = 0;
  s.sensor.gamma = 1.0;
  s.vignetting = false;
  s.exposure = ExposureFor(s, 1.0, 0.5, 0.5);
  Camera camera = CameraFromOpenCv(
      (Eigen::Matrix3d() << 2000, 0, 31.5, 0, 2000, 31.5, 0, 0, 1).finished(), {}, 64, 64);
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

}  // namespace
}  // namespace benthic
