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
      if (renderer.Occluded(hit.point + 1e-4 * hit.normal, to_light, r - 1e-3)) continue;
    }
    const double e = light.intensity * std::pow(cos_beam, light.beam_exponent) * cos_surface /
                     (r * r);  // pow: once per pixel, not per sample
    const Rgb t = Transmission(s.water, r);
    for (int c = 0; c < 3; ++c) sum[c] += e * t[c];
  }
  for (int c = 0; c < 3; ++c) sum[c] *= albedo[c] / kPi;
  return sum;
}

}  // namespace

Renderer::Renderer(const TriangleMesh& mesh, const AlbedoMap& albedo)
    : mesh_(mesh), albedo_(albedo) {
  // No "threads=N": Embree runs on oneTBB and would cap the whole process at N threads.
  device_ = rtcNewDevice(nullptr);
  Ensure(device_ != nullptr, "Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  // Watertight: a ray through a shared edge or vertex hits one of the triangles.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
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

  return Refine(origin, d, rh.hit.primID, rh.ray.tfar, true);
}

void Renderer::Cast4(const Eigen::Vector3d* origins, const Eigen::Vector3d* d, int count,
                     std::optional<SurfaceHit>* hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(16) RTCRayHit4 rh{};
  alignas(16) int valid[4] = {0, 0, 0, 0};
  for (int i = 0; i < count; ++i) {
    valid[i] = -1;
    rh.ray.org_x[i] = static_cast<float>(origins[i].x());
    rh.ray.org_y[i] = static_cast<float>(origins[i].y());
    rh.ray.org_z[i] = static_cast<float>(origins[i].z());
    rh.ray.dir_x[i] = static_cast<float>(d[i].x());
    rh.ray.dir_y[i] = static_cast<float>(d[i].y());
    rh.ray.dir_z[i] = static_cast<float>(d[i].z());
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = std::numeric_limits<float>::infinity();
    rh.ray.mask[i] = 0xffffffffu;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect4(valid, scene_, &context, &rh);
  for (int i = 0; i < count; ++i) {
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hits[i].reset();
    } else {
      hits[i] = Refine(origins[i], d[i], rh.hit.primID[i], rh.ray.tfar[i], false);
    }
  }
}

SurfaceHit Renderer::WithNormal(const SurfaceHit& hit) const {
  SurfaceHit out = hit;
  const Eigen::Vector3i tri = mesh_.triangles[hit.triangle];
  const Eigen::Vector3d a = mesh_.vertices[tri[0]].cast<double>();
  const Eigen::Vector3d b = mesh_.vertices[tri[1]].cast<double>();
  const Eigen::Vector3d c = mesh_.vertices[tri[2]].cast<double>();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  // Barycentric weights of the point, for the interpolated normal.
  const Eigen::Vector3d& p = hit.point;
  const double area2 = n.squaredNorm();
  const double wa = (b - p).cross(c - p).dot(n) / area2;
  const double wb = (c - p).cross(a - p).dot(n) / area2;
  const double wc = 1.0 - wa - wb;
  out.normal = (wa * mesh_.normals[tri[0]].cast<double>() +
                wb * mesh_.normals[tri[1]].cast<double>() +
                wc * mesh_.normals[tri[2]].cast<double>())
                   .normalized();
  return out;
}

SurfaceHit Renderer::Refine(const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                            unsigned triangle, double embree_distance, bool with_normal) const {
  // Intersect the ray with the hit triangle's plane exactly, in double precision.
  const Eigen::Vector3i tri = mesh_.triangles[triangle];
  const Eigen::Vector3d a = mesh_.vertices[tri[0]].cast<double>();
  const Eigen::Vector3d b = mesh_.vertices[tri[1]].cast<double>();
  const Eigen::Vector3d c = mesh_.vertices[tri[2]].cast<double>();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double denom = n.dot(d);
  SurfaceHit hit;
  hit.distance = std::abs(denom) > 1e-15 ? n.dot(a - origin) / denom : embree_distance;
  hit.point = origin + hit.distance * d;
  hit.triangle = triangle;
  return with_normal ? WithNormal(hit) : hit;
}

bool Renderer::Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                        double distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x());
  ray.org_y = static_cast<float>(origin.y());
  ray.org_z = static_cast<float>(origin.z());
  ray.dir_x = static_cast<float>(d.x());
  ray.dir_y = static_cast<float>(d.y());
  ray.dir_z = static_cast<float>(d.z());
  ray.tnear = 0.0f;
  ray.tfar = static_cast<float>(distance);
  ray.mask = 0xffffffffu;
  rtcOccluded1(scene_, &context, &ray);
  return ray.tfar < 0;  // Embree sets tfar to -inf when something blocks the ray
}

RayGrid::RayGrid(const Camera& camera) : width_(camera.width), height_(camera.height) {
  xy_.resize(static_cast<std::size_t>(width_ + 1) * (height_ + 1));
  tbb::parallel_for(0, height_ + 1, [&](int v) {
    for (int u = 0; u <= width_; ++u) {
      const Eigen::Vector3d ray = CameraRayFromImage(camera, {double(u), double(v)});
      xy_[static_cast<std::size_t>(v) * (width_ + 1) + u] = ray.head<2>().cast<float>();
    }
  });
}

Eigen::Vector3d RayGrid::Ray(double u, double v) const {
  const int i = std::clamp(static_cast<int>(u), 0, width_ - 1);
  const int j = std::clamp(static_cast<int>(v), 0, height_ - 1);
  const double fu = u - i, fv = v - j;
  const std::size_t row = static_cast<std::size_t>(width_ + 1);
  const Eigen::Vector2f& a = xy_[j * row + i];
  const Eigen::Vector2f& b = xy_[j * row + i + 1];
  const Eigen::Vector2f& c = xy_[(j + 1) * row + i];
  const Eigen::Vector2f& d = xy_[(j + 1) * row + i + 1];
  const Eigen::Vector2d xy = ((1 - fv) * ((1 - fu) * a.cast<double>() + fu * b.cast<double>()) +
                              fv * ((1 - fu) * c.cast<double>() + fu * d.cast<double>()));
  return {xy.x(), xy.y(), 1.0};
}

namespace {

// value = round(255 * signal^(1/gamma)) through a table over [0, 1].
class Encoder {
 public:
  explicit Encoder(double gamma) : table_(kSteps + 1) {
    for (int i = 0; i <= kSteps; ++i) {
      table_[i] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(double(i) / kSteps, 1.0 / gamma)));
    }
  }
  std::uint8_t operator()(double signal) const {
    return table_[static_cast<int>(std::lround(std::clamp(signal, 0.0, 1.0) * kSteps))];
  }

 private:
  static constexpr int kSteps = 1 << 16;
  std::vector<std::uint8_t> table_;
};

}  // namespace

// One view's camera, pose and settings, shared by its pixels.
struct Renderer::ViewState {
  const Camera& camera;
  const RayGrid& grid;
  const Rigid3d& cam_from_world;
  const Rigid3d& rig_from_world;
  const RenderSettings& settings;
  Eigen::Matrix3d world_from_cam;
  Eigen::Vector3d origin;
  std::uint64_t seed;
  Encoder encode;
  bool ground_truth;

  // The world ray of a camera ray (z = 1, in air): from the camera centre, or from the exit
  // point of the flat port's window, bent into the water.
  void WorldRay(const Eigen::Vector3d& ray, Eigen::Vector3d* from, Eigen::Vector3d* direction) const {
    if (settings.port) {
      const PortRay bent = RefractThroughFlatPort(*settings.port, ray);
      *from = origin + world_from_cam * bent.origin;
      *direction = world_from_cam * bent.direction;
    } else {
      *from = origin;
      *direction = (world_from_cam * ray).normalized();
    }
  }
};

namespace {

// What the sensor reads for a noise-free `signal`: photon and read noise, two independent
// normals from one Box-Muller pair hashed from the pixel and channel.
double Measure(double signal, const RenderSettings& s, std::uint64_t pixel_hash, int channel) {
  if (!s.noise) return signal;
  const double radius =
      std::sqrt(-2.0 * std::log(1.0 - HashToUnit(HashInts(pixel_hash, channel, 1))));
  const double angle = 6.283185307179586 * HashToUnit(HashInts(pixel_hash, channel, 2));
  const double electrons = std::max(0.0, signal) * s.sensor.full_well_e;
  const double shot = std::sqrt(electrons) * radius * std::cos(angle);
  const double read = s.sensor.read_noise_e * radius * std::sin(angle);
  return (electrons + shot + read) / s.sensor.full_well_e;
}

}  // namespace

void Renderer::RenderPixel(const ViewState& v, int x, int y, RenderedView* view,
                           std::uint64_t* rays) const {
  const RenderSettings& s = v.settings;
  const std::size_t p = static_cast<std::size_t>(y) * v.camera.width + x;
  constexpr double kEdge = 0.005;  // metres: a sample this far from the centre's hit is an edge
  // The pixel centre, along its exact ray: the depth, and the shading of this pixel's surface
  // as observed = albedo * gain + offset.
  Eigen::Vector3d centre_from, centre_direction;
  v.WorldRay(CameraRayFromImage(v.camera, {x + 0.5, y + 0.5}), &centre_from, &centre_direction);
  const auto centre = Cast(centre_from, centre_direction);
  ++*rays;
  Rgb gain{0, 0, 0}, offset = s.water.backscatter;
  if (centre) {
    offset = Backscatter(s.water, centre->distance);
    gain = ObservedFromSurface(
        s.water, SurfaceRadiance(*this, *centre, {1, 1, 1}, v.rig_from_world, s, rays),
        centre->distance);
    for (int c = 0; c < 3; ++c) gain[c] -= offset[c];
    if (v.ground_truth) view->depth[p] = static_cast<float>((v.cam_from_world * centre->point).z());
  }
  // The samples, four rays at a time.
  const int n = std::max(1, s.samples_per_axis);
  Rgb sum{0, 0, 0}, albedo_sum{0, 0, 0};
  for (int first = 0; first < n * n; first += 4) {
    const int count = std::min(4, n * n - first);
    Eigen::Vector3d in_camera[4], origins[4], directions[4];
    for (int k = 0; k < count; ++k) {
      const int sx = (first + k) % n, sy = (first + k) / n;
      const std::uint64_t h = HashInts(v.seed, x, y, first + k);
      // COLMAP's convention: pixel x covers [x, x + 1).
      in_camera[k] = v.grid.Ray(x + (sx + HashToUnit(h)) / n, y + (sy + HashToUnit(HashInts(h, 1))) / n);
      v.WorldRay(in_camera[k], &origins[k], &directions[k]);
    }
    std::optional<SurfaceHit> hits[4];
    Cast4(origins, directions, count, hits);
    *rays += count;
    for (int k = 0; k < count; ++k) {
      Rgb albedo{0, 0, 0}, radiance = s.water.backscatter;
      if (hits[k]) {
        const SurfaceHit& hit = *hits[k];
        albedo = albedo_.At(hit.point.x(), hit.point.y());
        if (centre && std::abs(hit.distance - centre->distance) < kEdge) {
          for (int c = 0; c < 3; ++c) radiance[c] = albedo[c] * gain[c] + offset[c];
        } else {  // a depth edge: this sample is shaded on its own
          const Rgb surface = SurfaceRadiance(*this, WithNormal(hit), albedo, v.rig_from_world, s, rays);
          radiance = ObservedFromSurface(s.water, surface, hit.distance);
        }
      }
      const double cos2 = 1.0 / in_camera[k].squaredNorm();
      const double vignette = s.vignetting ? cos2 * cos2 : 1.0;
      for (int c = 0; c < 3; ++c) {
        sum[c] += radiance[c] * vignette;
        albedo_sum[c] += albedo[c];
      }
    }
  }
  const std::uint64_t pixel_hash = HashInts(v.seed ^ 0x5eed, x, y);
  for (int c = 0; c < 3; ++c) {
    const double signal = s.exposure * sum[c] / (n * n);
    view->linear[3 * p + c] = static_cast<float>(signal);
    view->rgb[3 * p + c] = v.encode(Measure(signal, s, pixel_hash, c));
    if (v.ground_truth) view->albedo[3 * p + c] = v.encode(albedo_sum[c] / (n * n));
  }
}

RenderedView Renderer::Render(const Camera& camera, const RayGrid& grid,
                              const Rigid3d& cam_from_world, const Rigid3d& rig_from_world,
                              const RenderSettings& s, std::uint64_t view_id,
                              bool ground_truth) const {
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
  const ViewState state{camera,
                        grid,
                        cam_from_world,
                        rig_from_world,
                        s,
                        world_from_cam.rotation.toRotationMatrix(),
                        world_from_cam.translation,
                        HashInts(s.seed, static_cast<std::int64_t>(view_id)),
                        Encoder(s.sensor.gamma),
                        ground_truth};
  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(0, camera.height, [&](int y) {
    std::uint64_t row_rays = 0;
    for (int x = 0; x < camera.width; ++x) RenderPixel(state, x, y, &view, &row_rays);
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
