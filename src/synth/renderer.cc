#include "benthic/synth/renderer.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "benthic/core/error.h"
#include "benthic/synth/noise.h"

namespace benthic {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Irradiance-weighted light reaching a surface point from each light, per channel, times
// albedo / pi: the radiance the surface sends back (before the path to the camera).
Rgb SurfaceRadiance(const Renderer& renderer, const SurfaceHit& hit, const Rgb& albedo,
                    const Rigid3d& rig_from_world, const RenderSettings& s, std::uint64_t* rays) {
  const Rigid3d world_from_rig = rig_from_world.Inverse();
  Rgb sum{0, 0, 0};
  for (const Light& light : s.lights) {
    const Eigen::Vector3d position = world_from_rig * light.position_in_rig;
    const Eigen::Vector3d axis = world_from_rig.rotation * light.axis_in_rig;
    Eigen::Vector3d to_light = position - hit.point;
    const double r = to_light.norm();
    if (r <= 1e-9) continue;
    to_light /= r;
    const double cos_surface = hit.normal.dot(to_light);
    const double cos_beam = -axis.dot(to_light);
    if (cos_surface <= 0 || cos_beam <= 0) continue;
    if (s.shadows) {
      ++*rays;
      const auto blocker = renderer.Cast(hit.point + 1e-4 * hit.normal, to_light);
      if (blocker && blocker->distance < r - 1e-3) continue;
    }
    const double e = light.intensity * std::pow(cos_beam, light.beam_exponent) * cos_surface /
                     (r * r);
    const Rgb t = Transmission(s.water, r);
    for (int c = 0; c < 3; ++c) sum[c] += e * t[c];
  }
  for (int c = 0; c < 3; ++c) sum[c] *= albedo[c] / kPi;
  return sum;
}

std::uint8_t Encode(double signal, double gamma) {
  const double v = std::pow(std::clamp(signal, 0.0, 1.0), 1.0 / gamma);
  return static_cast<std::uint8_t>(std::lround(255.0 * v));
}

}  // namespace

Renderer::Renderer(const TriangleMesh& mesh, const AlbedoMap& albedo)
    : mesh_(mesh), albedo_(albedo) {
  device_ = rtcNewDevice("threads=1");  // callers parallelise; Embree only traverses
  Ensure(device_ != nullptr, "Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.vertices[i][k];
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
      mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(scene_);
}

Renderer::~Renderer() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

std::optional<SurfaceHit> Renderer::Cast(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& d) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  // Refine in double precision: intersect the ray with the hit triangle's plane exactly.
  const Eigen::Vector3i tri = mesh_.triangles[rh.hit.primID];
  const Eigen::Vector3d a = mesh_.vertices[tri[0]].cast<double>();
  const Eigen::Vector3d b = mesh_.vertices[tri[1]].cast<double>();
  const Eigen::Vector3d c = mesh_.vertices[tri[2]].cast<double>();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double denom = n.dot(d);
  SurfaceHit hit;
  hit.distance = std::abs(denom) > 1e-15 ? n.dot(a - origin) / denom : rh.ray.tfar;
  hit.point = origin + hit.distance * d;
  hit.triangle = rh.hit.primID;
  // Barycentric weights of the refined point, for the normal.
  const Eigen::Vector3d p = hit.point;
  const double area = n.norm();
  const double wa = (b - p).cross(c - p).dot(n) / (area * area);
  const double wb = (c - p).cross(a - p).dot(n) / (area * area);
  const double wc = 1.0 - wa - wb;
  hit.normal = (wa * mesh_.normals[tri[0]].cast<double>() +
                wb * mesh_.normals[tri[1]].cast<double>() +
                wc * mesh_.normals[tri[2]].cast<double>())
                   .normalized();
  return hit;
}

Rgb Renderer::Radiance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       const Rigid3d& rig_from_world, const RenderSettings& s, Rgb* albedo,
                       std::uint64_t* rays) const {
  std::uint64_t local = 0;
  if (rays == nullptr) rays = &local;
  ++*rays;
  const auto hit = Cast(origin, direction);
  if (!hit) {
    if (albedo) *albedo = {0, 0, 0};
    return s.water.backscatter;  // the veiling light of an endless water column
  }
  const Rgb a = albedo_.At(hit->point.x(), hit->point.y());
  if (albedo) *albedo = a;
  return ObservedFromSurface(s.water, SurfaceRadiance(*this, *hit, a, rig_from_world, s, rays),
                             hit->distance);
}

RenderedView Renderer::Render(const Camera& camera, const Rigid3d& cam_from_world,
                              const Rigid3d& rig_from_world, const RenderSettings& s,
                              std::uint64_t view_id, bool ground_truth) const {
  RenderedView view;
  view.width = camera.width;
  view.height = camera.height;
  const std::size_t pixels = static_cast<std::size_t>(camera.width) * camera.height;
  view.rgb.resize(pixels * 3);
  view.linear.resize(pixels * 3);
  if (ground_truth) {
    view.depth.assign(pixels, std::numeric_limits<float>::quiet_NaN());
    view.albedo.resize(pixels * 3);
  }
  const Rigid3d world_from_cam = cam_from_world.Inverse();
  const Eigen::Vector3d origin = world_from_cam.translation;
  const int n = std::max(1, s.samples_per_axis);
  const std::uint64_t seed = HashInts(s.seed, static_cast<std::int64_t>(view_id));

  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(0, camera.height, [&](int y) {
    std::uint64_t row_rays = 0;
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * camera.width + x;
      Rgb sum{0, 0, 0}, albedo_sum{0, 0, 0};
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const std::uint64_t h = HashInts(seed, x, y, sy * n + sx);
          const double u = x + (sx + HashToUnit(h)) / n;  // COLMAP: pixel x covers [x, x + 1)
          const double v = y + (sy + HashToUnit(HashInts(h, 1))) / n;
          const Eigen::Vector3d ray = CameraRayFromImage(camera, {u, v});
          const Eigen::Vector3d direction = (world_from_cam.rotation * ray).normalized();
          Rgb albedo;
          Rgb radiance = Radiance(origin, direction, rig_from_world, s, &albedo, &row_rays);
          const double cos_axis = 1.0 / ray.norm();
          const double vignette = s.vignetting ? std::pow(cos_axis, 4) : 1.0;
          for (int c = 0; c < 3; ++c) {
            sum[c] += radiance[c] * vignette;
            albedo_sum[c] += albedo[c];
          }
        }
      }
      for (int c = 0; c < 3; ++c) {
        const double signal = s.exposure * sum[c] / (n * n);
        view.linear[3 * p + c] = static_cast<float>(signal);
        double measured = signal;
        if (s.noise) {
          const double electrons = std::max(0.0, signal) * s.sensor.full_well_e;
          const std::uint64_t h = HashInts(seed ^ 0x5eed, x, y, 16 + c);
          const double shot = std::sqrt(electrons) * HashToGaussian(h, HashInts(h, 2));
          const double read = s.sensor.read_noise_e * HashToGaussian(HashInts(h, 3), HashInts(h, 4));
          measured = (electrons + shot + read) / s.sensor.full_well_e;
        }
        view.rgb[3 * p + c] = Encode(measured, s.sensor.gamma);
        if (ground_truth) view.albedo[3 * p + c] = Encode(albedo_sum[c] / (n * n), s.sensor.gamma);
      }
      if (ground_truth) {
        const Eigen::Vector3d ray = CameraRayFromImage(camera, {x + 0.5, y + 0.5});
        const auto hit = Cast(origin, (world_from_cam.rotation * ray).normalized());
        ++row_rays;
        if (hit) view.depth[p] = static_cast<float>((cam_from_world * hit->point).z());
      }
    }
    rays += row_rays;
  });
  view.rays = rays.load();
  return view;
}

double ExposureFor(const RenderSettings& settings, double distance, double albedo,
                   double target) {
  // A flat surface facing the rig, straight below the rig centre (between the lights).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Light& l : settings.lights) centre += l.position_in_rig;
  if (!settings.lights.empty()) centre /= static_cast<double>(settings.lights.size());
  const Eigen::Vector3d point = centre + Eigen::Vector3d(0, 0, distance);
  double irradiance = 0;
  for (const Light& l : settings.lights) {
    const Eigen::Vector3d to_light = l.position_in_rig - point;
    const double r = to_light.norm();
    const double cos_surface = -to_light.z() / r;  // the surface's normal is -z (rig frame)
    const double cos_beam = -l.axis_in_rig.dot(to_light / r);
    irradiance += l.intensity * std::pow(std::max(0.0, cos_beam), l.beam_exponent) *
                  std::max(0.0, cos_surface) / (r * r) * Transmission(settings.water, r)[1];
  }
  const double radiance = albedo / kPi * irradiance * Transmission(settings.water, distance)[1];
  Ensure(radiance > 0, "ExposureFor: the lights do not reach the surface");
  return target / radiance;
}

}  // namespace benthic
