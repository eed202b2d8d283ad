#include "benthic/synth/renderer.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "benthic/core/error.h"
#include "benthic/image/sampling.h"
#include "benthic/synth/noise.h"
#include "sensor_response.h"

namespace benthic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSpan = 16;  // pixels shaded together: packets of 16 centre rays, 16 sample rays
static_assert(kSpan <= Renderer::kPacket,
              "a span's centre rays and lit points fill at most one packet");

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
  ResponseEncoder encode;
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
      caster_.OccludedPacket(from, direction, shadow_length, paths, blocked);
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

// A span's pixels and the arrays its steps hand on, kSpan-sized, on the stack of RenderSpan.
struct Renderer::Span {
  Span(int x0_in, int y_in, int count_in) : x0(x0_in), y(y_in), count(count_in) {}
  int x0, y, count;                         // pixels x0 .. x0 + count - 1 of row y
  std::optional<SurfaceHit> centre[kSpan];  // the exact hit along each pixel centre's ray
  Rgb gain[kSpan], offset[kSpan];           // at the centre: observed = albedo * gain + offset
  std::uint64_t pixel_hash[kSpan];          // the start of each pixel's chain of hashes
  Rgb sum[kSpan], albedo_sum[kSpan];        // over the pixel's samples: vignetted radiance, albedo
};

namespace {

constexpr double kEdge = 0.005;  // metres: a sample this far from the centre's hit is an edge

int SamplesPerAxis(const RenderSettings& s) { return std::max(1, s.samples_per_axis); }

}  // namespace

void Renderer::RenderSpan(const ViewState& v, int x0, int y, int count, RenderedView* view,
                          std::uint64_t* rays) const {
  Span span(x0, y, count);
  ShadeCentres(v, &span, view, rays);
  SampleSpan(v, &span, rays);
  WriteSpan(v, span, view);
}

void Renderer::ShadeCentres(const ViewState& v, Span* span, RenderedView* view,
                            std::uint64_t* rays) const {
  const RenderSettings& s = v.settings;
  const int x0 = span->x0, y = span->y, count = span->count;
  std::optional<SurfaceHit>* centre = span->centre;
  // The pixel centres, along their exact rays: the depth, and the shading of each pixel's
  // surface as observed = albedo * gain + offset.
  Eigen::Vector3d from[kPacket], direction[kPacket];
  for (int k = 0; k < count; ++k) v.WorldRay(v.grid.Centre(x0 + k, y), &from[k], &direction[k]);
  std::optional<RayHit> hits[kPacket];
  caster_.CastPacket(from, direction, count, hits, true);
  *rays += count;
  SurfaceHit lit[kSpan];
  int lit_pixel[kSpan], lit_count = 0;
  for (int k = 0; k < count; ++k) {
    if (!hits[k]) continue;
    centre[k] = WithNormal(*hits[k]);
    lit[lit_count] = *centre[k];
    lit_pixel[lit_count++] = k;
  }
  Rgb irradiance[kPacket];
  Irradiance(v, lit, lit_count, irradiance, rays);
  for (int k = 0; k < count; ++k) {
    span->gain[k] = {0, 0, 0};
    span->offset[k] = s.water.backscatter;
  }
  for (int i = 0; i < lit_count; ++i) {
    const int k = lit_pixel[i];
    const double distance = centre[k]->distance;
    // ObservedFromSurface(albedo * E / pi, d) = albedo * gain + offset.
    const Rgb t = Transmission(s.water, distance);
    span->offset[k] = Backscatter(s.water, distance);
    for (int c = 0; c < 3; ++c) span->gain[k][c] = irradiance[i][c] / kPi * t[c];
    if (v.ground_truth) {
      const std::size_t p = static_cast<std::size_t>(y) * v.camera.width + x0 + k;
      view->depth[p] = static_cast<float>((v.cam_from_world * centre[k]->point).z());
    }
  }
}

void Renderer::SampleSpan(const ViewState& v, Span* span, std::uint64_t* rays) const {
  const RenderSettings& s = v.settings;
  const int x0 = span->x0, y = span->y, count = span->count;
  // The samples of all the span's pixels, a packet at a time.
  const int n = SamplesPerAxis(s);
  const int per_pixel = n * n;
  for (int k = 0; k < count; ++k) span->sum[k] = span->albedo_sum[k] = {0, 0, 0};
  const double inverse_n = 1.0 / n;
  // Every random number of a pixel comes from a chain of hashes of its seed: the samples'
  // jitter, then the sensor noise.
  for (int k = 0; k < count; ++k) span->pixel_hash[k] = HashInts(v.seed, x0 + k, y);
  Eigen::Vector3d from[kPacket], direction[kPacket], in_camera[kPacket];
  int k = 0, sx = 0, sy = 0;  // the next sample: pixel x0 + k, stratum (sx, sy)
  for (int first = 0; first < count * per_pixel; first += kPacket) {
    const int rays_here = std::min(kPacket, count * per_pixel - first);
    int pixel_of[kPacket];
    for (int i = 0; i < rays_here; ++i) {
      const int x = x0 + k;
      const std::uint64_t h = HashMix(span->pixel_hash[k] + 1 + sy * n + sx);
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
    std::optional<RayHit> hits[kPacket];
    caster_.CastPacket(from, direction, rays_here, hits, false);
    *rays += rays_here;
    Rgb albedo[kPacket], radiance[kPacket];
    ShadeSamples(v, *span, hits, pixel_of, rays_here, albedo, radiance, rays);
    for (int i = 0; i < rays_here; ++i) {
      const int k = pixel_of[i];
      const double cos2 = 1.0 / in_camera[i].squaredNorm();
      const double vignette = s.vignetting ? cos2 * cos2 : 1.0;
      for (int c = 0; c < 3; ++c) {
        span->sum[k][c] += radiance[i][c] * vignette;
        span->albedo_sum[k][c] += albedo[i][c];
      }
    }
  }
}

void Renderer::ShadeSamples(const ViewState& v, const Span& span,
                            const std::optional<RayHit>* hits, const int* pixel_of, int count,
                            Rgb* albedo, Rgb* radiance, std::uint64_t* rays) const {
  const RenderSettings& s = v.settings;
  SurfaceHit edges[kPacket];
  int edge_sample[kPacket], edge_count = 0;
  for (int i = 0; i < count; ++i) {
    const int k = pixel_of[i];
    albedo[i] = {0, 0, 0};
    radiance[i] = s.water.backscatter;
    if (!hits[i]) continue;
    const RayHit& hit = *hits[i];
    albedo[i] = albedo_.At(hit.point.x(), hit.point.y());
    if (span.centre[k] && std::abs(hit.distance - span.centre[k]->distance) < kEdge) {
      for (int c = 0; c < 3; ++c) {
        radiance[i][c] = albedo[i][c] * span.gain[k][c] + span.offset[k][c];
      }
    } else {  // a depth edge: this sample is shaded on its own
      edges[edge_count] = WithNormal(hit);
      edge_sample[edge_count++] = i;
    }
  }
  Rgb irradiance[kPacket];
  Irradiance(v, edges, edge_count, irradiance, rays);
  for (int e = 0; e < edge_count; ++e) {
    const int i = edge_sample[e];
    Rgb surface;
    for (int c = 0; c < 3; ++c) surface[c] = irradiance[e][c] * albedo[i][c] / kPi;
    radiance[i] = ObservedFromSurface(s.water, surface, edges[e].distance);
  }
}

void Renderer::WriteSpan(const ViewState& v, const Span& span, RenderedView* view) const {
  const RenderSettings& s = v.settings;
  const int n = SamplesPerAxis(s);
  const int per_pixel = n * n;
  for (int k = 0; k < span.count; ++k) {
    const int x = span.x0 + k;
    const std::size_t p = static_cast<std::size_t>(span.y) * v.camera.width + x;
    Rgb signal;
    for (int c = 0; c < 3; ++c) signal[c] = s.exposure * span.sum[k][c] / per_pixel;
    const Rgb measured = MeasureSignal(signal, s, span.pixel_hash[k] ^ 0x5eed5eed5eed5eedull);
    for (int c = 0; c < 3; ++c) {
      view->linear[3 * p + c] = static_cast<float>(signal[c]);
      view->rgb[3 * p + c] = v.encode(measured[c]);
      if (v.ground_truth) view->albedo[3 * p + c] = v.encode(span.albedo_sum[k][c] / per_pixel);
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
                        ResponseEncoder(s.sensor.gamma),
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
