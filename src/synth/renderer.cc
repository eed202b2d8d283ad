#include "benthic/synth/renderer.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "benthic/core/error.h"
#include "benthic/image/sampling.h"
#include "benthic/synth/noise.h"

namespace benthic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPacket = 16;  // Embree's widest packet: the sample rays of a span of pixels
constexpr int kSpan = 16;    // pixels shaded together: packets of 16 centre rays, 16 sample rays
static_assert(kSpan <= kPacket, "a span's centre rays and lit points fill at most one packet");

// cos^m off a light's axis; a whole m (the presets' 5) by multiplication, not std::pow.
double BeamFalloff(double cos_beam, double m) {
  if (m >= 0 && m <= 16 && m == std::floor(m)) {
    double out = 1;
    for (int i = 0; i < static_cast<int>(m); ++i) out *= cos_beam;
    return out;
  }
  return std::pow(cos_beam, m);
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
      mesh.faces.size()));
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh.faces[i][k]);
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

void Renderer::CastPacket(const Eigen::Vector3d* origins, const Eigen::Vector3d* d, int count,
                          std::optional<SurfaceHit>* hits, bool exact) const {
  Ensure(count >= 0 && count <= kPacket, "Renderer::CastPacket: at most 16 rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring pixels' rays
  alignas(64) RTCRayHit16 rh{};
  alignas(64) int valid[kPacket] = {};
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
  rtcIntersect16(valid, scene_, &context, &rh);
  for (int i = 0; i < count; ++i) {
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hits[i].reset();
    } else if (exact) {
      hits[i] = Refine(origins[i], d[i], rh.hit.primID[i], rh.ray.tfar[i], false);
    } else {
      SurfaceHit& hit = hits[i].emplace();
      hit.distance = rh.ray.tfar[i];
      hit.point = origins[i] + hit.distance * d[i];
      hit.triangle = rh.hit.primID[i];
    }
  }
}

void Renderer::OccludedPacket(const Eigen::Vector3d* origins, const Eigen::Vector3d* d,
                              const double* distances, int count, bool* occluded) const {
  Ensure(count >= 0 && count <= kPacket, "Renderer::OccludedPacket: at most 16 rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRay16 ray{};
  alignas(64) int valid[kPacket] = {};
  for (int i = 0; i < count; ++i) {
    valid[i] = -1;
    ray.org_x[i] = static_cast<float>(origins[i].x());
    ray.org_y[i] = static_cast<float>(origins[i].y());
    ray.org_z[i] = static_cast<float>(origins[i].z());
    ray.dir_x[i] = static_cast<float>(d[i].x());
    ray.dir_y[i] = static_cast<float>(d[i].y());
    ray.dir_z[i] = static_cast<float>(d[i].z());
    ray.tnear[i] = 0.0f;
    ray.tfar[i] = static_cast<float>(distances[i]);
    ray.mask[i] = 0xffffffffu;
  }
  rtcOccluded16(valid, scene_, &context, &ray);
  for (int i = 0; i < count; ++i) occluded[i] = ray.tfar[i] < 0;  // -inf: something blocks it
}

SurfaceHit Renderer::WithNormal(const SurfaceHit& hit) const {
  SurfaceHit out = hit;
  const Eigen::Vector3i tri = mesh_.faces[hit.triangle];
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
  const Eigen::Vector3i tri = mesh_.faces[triangle];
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
  centres_.resize(static_cast<std::size_t>(width_) * height_);
  tbb::parallel_for(0, height_ + 1, [&](int v) {
    for (int u = 0; u <= width_; ++u) {
      const Eigen::Vector3d ray = CameraRayFromImage(camera, {double(u), double(v)});
      xy_[static_cast<std::size_t>(v) * (width_ + 1) + u] = ray.head<2>().cast<float>();
      if (u < width_ && v < height_) {
        centres_[static_cast<std::size_t>(v) * width_ + u] =
            CameraRayFromImage(camera, ColmapFromOpenCvPixel({double(u), double(v)})).head<2>();
      }
    }
  });
}

Eigen::Vector3d RayGrid::Centre(int x, int y) const {
  const Eigen::Vector2d& xy = centres_[static_cast<std::size_t>(y) * width_ + x];
  return {xy.x(), xy.y(), 1.0};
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
  const Eigen::Vector2d xy = BilinearBlend<Eigen::Vector2d>(a.cast<double>(), b.cast<double>(),
                                                             c.cast<double>(), d.cast<double>(), fu, fv);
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
    return table_[static_cast<int>(std::clamp(signal, 0.0, 1.0) * kSteps + 0.5)];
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
  std::vector<Eigen::Vector3d> light_positions;  // world
  std::vector<Eigen::Vector3d> light_axes;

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

// What the sensor reads for a noise-free `signal` in each channel: photon and read noise. Their
// sum is normal with variance electrons + read_noise^2. The deviates come in pairs from
// Marsaglia's polar method on a chain of hashes that starts at `noise_hash`.
Rgb Measure(const Rgb& signal, const RenderSettings& s, std::uint64_t noise_hash) {
  if (!s.noise) return signal;
  double normal[4];
  std::uint64_t h = noise_hash;
  for (int pair = 0; pair < 2; ++pair) {
    while (true) {
      h = HashMix(h);
      const double a = 2 * HashToUnit(h) - 1;
      h = HashMix(h);
      const double b = 2 * HashToUnit(h) - 1;
      const double r2 = a * a + b * b;
      if (r2 <= 0 || r2 >= 1) continue;
      const double f = std::sqrt(-2.0 * std::log(r2) / r2);
      normal[2 * pair] = a * f;
      normal[2 * pair + 1] = b * f;
      break;
    }
  }
  Rgb out;
  const double read2 = s.sensor.read_noise_e * s.sensor.read_noise_e;
  for (int c = 0; c < 3; ++c) {
    const double electrons = std::max(0.0, signal[c]) * s.sensor.full_well_e;
    out[c] = (electrons + std::sqrt(electrons + read2) * normal[c]) / s.sensor.full_well_e;
  }
  return out;
}

}  // namespace

void Renderer::Irradiance(const ViewState& v, const SurfaceHit* hits, int count, Rgb* irradiance,
                          std::uint64_t* rays) const {
  const RenderSettings& s = v.settings;
  // The paths to the lights that face the surface and the light, cast as packets of shadow rays.
  Eigen::Vector3d from[kPacket], direction[kPacket];
  double shadow_length[kPacket], range[kPacket], weight[kPacket];
  int owner[kPacket];
  int paths = 0;
  const auto add_visible = [&] {
    bool blocked[kPacket] = {};
    if (s.shadows) {
      OccludedPacket(from, direction, shadow_length, paths, blocked);
      *rays += paths;
    }
    for (int i = 0; i < paths; ++i) {
      if (blocked[i]) continue;
      const Rgb t = Transmission(s.water, range[i]);
      for (int c = 0; c < 3; ++c) irradiance[owner[i]][c] += weight[i] * t[c];
    }
    paths = 0;
  };
  for (int h = 0; h < count; ++h) {
    irradiance[h] = {0, 0, 0};
    const SurfaceHit& hit = hits[h];
    for (std::size_t l = 0; l < s.lights.size(); ++l) {
      Eigen::Vector3d to_light = v.light_positions[l] - hit.point;
      const double r = to_light.norm();
      if (r <= 1e-9) continue;
      to_light /= r;
      const double cos_surface = hit.normal.dot(to_light);
      const double cos_beam = -v.light_axes[l].dot(to_light);
      if (cos_surface <= 0 || cos_beam <= 0) continue;
      const Light& light = s.lights[l];
      from[paths] = hit.point + 1e-4 * hit.normal;
      direction[paths] = to_light;
      shadow_length[paths] = r - 1e-3;
      range[paths] = r;
      weight[paths] = light.intensity * BeamFalloff(cos_beam, light.beam_exponent) *
                      cos_surface / (r * r);
      owner[paths] = h;
      if (++paths == kPacket) add_visible();
    }
  }
  if (paths > 0) add_visible();
}

void Renderer::RenderSpan(const ViewState& v, int x0, int y, int count, RenderedView* view,
                          std::uint64_t* rays) const {
  const RenderSettings& s = v.settings;
  constexpr double kEdge = 0.005;  // metres: a sample this far from the centre's hit is an edge
  // The pixel centres, along their exact rays: the depth, and the shading of each pixel's
  // surface as observed = albedo * gain + offset.
  Eigen::Vector3d from[kPacket], direction[kPacket], in_camera[kPacket];
  std::optional<SurfaceHit> centre[kSpan];
  for (int k = 0; k < count; ++k) v.WorldRay(v.grid.Centre(x0 + k, y), &from[k], &direction[k]);
  CastPacket(from, direction, count, centre, true);
  *rays += count;
  SurfaceHit lit[kSpan];
  int lit_pixel[kSpan], lit_count = 0;
  for (int k = 0; k < count; ++k) {
    if (!centre[k]) continue;
    centre[k] = WithNormal(*centre[k]);
    lit[lit_count] = *centre[k];
    lit_pixel[lit_count++] = k;
  }
  Rgb irradiance[kPacket];
  Irradiance(v, lit, lit_count, irradiance, rays);
  Rgb gain[kSpan], offset[kSpan];
  for (int k = 0; k < count; ++k) {
    gain[k] = {0, 0, 0};
    offset[k] = s.water.backscatter;
  }
  for (int i = 0; i < lit_count; ++i) {
    const int k = lit_pixel[i];
    const double distance = centre[k]->distance;
    // ObservedFromSurface(albedo * E / pi, d) = albedo * gain + offset.
    const Rgb t = Transmission(s.water, distance);
    offset[k] = Backscatter(s.water, distance);
    for (int c = 0; c < 3; ++c) gain[k][c] = irradiance[i][c] / kPi * t[c];
    if (v.ground_truth) {
      const std::size_t p = static_cast<std::size_t>(y) * v.camera.width + x0 + k;
      view->depth[p] = static_cast<float>((v.cam_from_world * centre[k]->point).z());
    }
  }

  // The samples of all the span's pixels, a packet at a time.
  const int n = std::max(1, s.samples_per_axis);
  const int per_pixel = n * n;
  Rgb sum[kSpan], albedo_sum[kSpan];
  for (int k = 0; k < count; ++k) sum[k] = albedo_sum[k] = {0, 0, 0};
  const double inverse_n = 1.0 / n;
  // Every random number of a pixel comes from a chain of hashes of its seed: the samples'
  // jitter, then the sensor noise.
  std::uint64_t pixel_hash[kSpan];
  for (int k = 0; k < count; ++k) pixel_hash[k] = HashInts(v.seed, x0 + k, y);
  int k = 0, sx = 0, sy = 0;  // the next sample: pixel x0 + k, stratum (sx, sy)
  for (int first = 0; first < count * per_pixel; first += kPacket) {
    const int rays_here = std::min(kPacket, count * per_pixel - first);
    int pixel_of[kPacket];
    for (int i = 0; i < rays_here; ++i) {
      const int x = x0 + k;
      const std::uint64_t h = HashMix(pixel_hash[k] + 1 + sy * n + sx);
      // COLMAP's convention: pixel x covers [x, x + 1).
      in_camera[i] = v.grid.Ray(x + (sx + HashToUnit(h)) * inverse_n,
                                y + (sy + HashToUnit(HashMix(h))) * inverse_n);
      v.WorldRay(in_camera[i], &from[i], &direction[i]);
      pixel_of[i] = k;
      if (++sx == n) {
        sx = 0;
        if (++sy == n) {
          sy = 0;
          ++k;
        }
      }
    }
    std::optional<SurfaceHit> hits[kPacket];
    CastPacket(from, direction, rays_here, hits, false);
    *rays += rays_here;
    Rgb albedo[kPacket], radiance[kPacket];
    SurfaceHit edges[kPacket];
    int edge_sample[kPacket], edge_count = 0;
    for (int i = 0; i < rays_here; ++i) {
      const int k = pixel_of[i];
      albedo[i] = {0, 0, 0};
      radiance[i] = s.water.backscatter;
      if (!hits[i]) continue;
      const SurfaceHit& hit = *hits[i];
      albedo[i] = albedo_.At(hit.point.x(), hit.point.y());
      if (centre[k] && std::abs(hit.distance - centre[k]->distance) < kEdge) {
        for (int c = 0; c < 3; ++c) radiance[i][c] = albedo[i][c] * gain[k][c] + offset[k][c];
      } else {  // a depth edge: this sample is shaded on its own
        edges[edge_count] = WithNormal(hit);
        edge_sample[edge_count++] = i;
      }
    }
    Irradiance(v, edges, edge_count, irradiance, rays);
    for (int e = 0; e < edge_count; ++e) {
      const int i = edge_sample[e];
      Rgb surface;
      for (int c = 0; c < 3; ++c) surface[c] = irradiance[e][c] * albedo[i][c] / kPi;
      radiance[i] = ObservedFromSurface(s.water, surface, edges[e].distance);
    }
    for (int i = 0; i < rays_here; ++i) {
      const int k = pixel_of[i];
      const double cos2 = 1.0 / in_camera[i].squaredNorm();
      const double vignette = s.vignetting ? cos2 * cos2 : 1.0;
      for (int c = 0; c < 3; ++c) {
        sum[k][c] += radiance[i][c] * vignette;
        albedo_sum[k][c] += albedo[i][c];
      }
    }
  }
  for (int k = 0; k < count; ++k) {
    const int x = x0 + k;
    const std::size_t p = static_cast<std::size_t>(y) * v.camera.width + x;
    Rgb signal;
    for (int c = 0; c < 3; ++c) signal[c] = s.exposure * sum[k][c] / per_pixel;
    const Rgb measured = Measure(signal, s, pixel_hash[k] ^ 0x5eed5eed5eed5eedull);
    for (int c = 0; c < 3; ++c) {
      view->linear[3 * p + c] = static_cast<float>(signal[c]);
      view->rgb[3 * p + c] = v.encode(measured[c]);
      if (v.ground_truth) view->albedo[3 * p + c] = v.encode(albedo_sum[k][c] / per_pixel);
    }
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
  ViewState state{camera,
                        grid,
                        cam_from_world,
                        rig_from_world,
                        s,
                        world_from_cam.rotation.toRotationMatrix(),
                        world_from_cam.translation,
                        HashInts(s.seed, static_cast<std::int64_t>(view_id)),
                        Encoder(s.sensor.gamma),
                        ground_truth,
                        {},
                        {}};
  const Rigid3d world_from_rig = rig_from_world.Inverse();
  for (const Light& light : s.lights) {
    state.light_positions.push_back(world_from_rig * light.position_in_rig);
    state.light_axes.push_back(world_from_rig.rotation * light.axis_in_rig);
  }
  std::atomic<std::uint64_t> rays{0};
  tbb::parallel_for(0, camera.height, [&](int y) {
    std::uint64_t row_rays = 0;
    for (int x = 0; x < camera.width; x += kSpan) {
      RenderSpan(state, x, y, std::min(kSpan, camera.width - x), &view, &row_rays);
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
