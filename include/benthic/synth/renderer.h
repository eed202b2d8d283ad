#pragma once
// The image formation of benthic-synth (equations in docs/synth.md):
//
//   for each pixel, n x n jittered samples (COLMAP pixel convention):
//     ray      = CameraRayFromImage(true camera, sample)       (OpenCV's distortion, inverted)
//                (with a flat port: bent through the window into the water, from its exit point)
//     hit      = the first surface along the ray (Embree)
//     J_c      = albedo_c / pi * sum over lights of
//                  I * cos^m(angle off the light's axis) * max(0, n . l) / r^2 * T_c(r) * visible
//     L_c      = J_c T_c(d) + B_c (1 - exp(-k_c d))           (water/water.h; d = camera to hit)
//     (a ray that hits nothing sees the veiling light B_c)
//   L is linear in the albedo: L_c = albedo_c * G_c + S_c. G and S vary slowly over a surface, so
//   they are computed once per pixel, along the exact ray through its centre, and each sample
//   uses its own albedo with them; a sample whose hit lies more than 5 mm from the centre's (a
//   depth edge) or a pixel whose centre misses is shaded in full for every sample. Sample rays
//   are interpolated from a grid of exact rays at pixel corners (RayGrid).
//   signal_c   = exposure * mean over samples of L_c * cos^4(angle off the optical axis)
//   electrons  = signal * full_well + sqrt(signal * full_well + read_noise^2) N(0,1)
//                (photon and read noise: independent normals, one of the summed variance)
//   value      = round(255 * clamp(electrons / full_well, 0, 1)^(1 / gamma))
//
// Every random number comes from a chain of hashes of (seed, view, pixel), so results do not
// depend on the number of threads. Sixteen neighbouring pixels are rendered together, so that
// their centre, shadow and sample rays go to Embree as packets of 16.
//
// Sources: geometry/ray_caster.h (the Embree ray casting), src/synth/ray_casting.cc (Renderer's
// hits with interpolated normals), renderer.cc (the image formation above), sensor_response.h
// (the noise and the camera response).
#include <cstdint>
#include <optional>
#include <vector>

#include "benthic/camera/flat_port.h"
#include "benthic/camera/rig.h"
#include "benthic/geometry/ray_caster.h"
#include "benthic/synth/rig_preset.h"
#include "benthic/synth/scene.h"
#include "benthic/water/water.h"

namespace benthic {

struct Light {
  Eigen::Vector3d position_in_rig;
  Eigen::Vector3d axis_in_rig{0, 0, 1};
  double intensity = 1.0;      // radiant intensity on the axis (arbitrary units)
  double beam_exponent = 2.0;  // cos^n falloff off the axis
};

struct RenderSettings {
  WaterProperties water = WaterPreset("pure");
  std::vector<Light> lights;
  SensorModel sensor;
  double exposure = 1.0;       // radiance to sensor signal
  int samples_per_axis = 2;    // 2 x 2 = 4 samples per pixel
  bool shadows = true;
  bool vignetting = true;      // natural cos^4 falloff
  bool noise = true;           // photon and read noise
  std::uint64_t seed = 7;
  // A flat-port housing: camera rays (in air, through the camera's own intrinsics) bend into the
  // water through the window (camera/flat_port.h); the water path starts at the window.
  std::optional<FlatPort> port;
};

// A ray's hit (geometry/ray_caster.h) with the surface's normal for shading.
struct SurfaceHit : RayHit {
  Eigen::Vector3d normal{0, 0, 0};  // interpolated vertex normal, unit
};

// One rendered view: 8-bit RGB (rows top to bottom) and, on request, the ground truth.
struct RenderedView {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;   // width * height * 3
  std::vector<float> linear;       // the noise-free signal, width * height * 3
  std::vector<float> depth;        // metres along the optical axis at pixel centres; NaN: none
  std::vector<std::uint8_t> albedo;  // encoded with the camera response, like rgb
  std::uint64_t rays = 0;            // rays cast (camera and shadow rays)
};

// Exact rays (z = 1) through every pixel corner of a camera; rays in between are bilinear.
// The rays through the pixel centres are kept exactly too (double precision).
class RayGrid {
 public:
  explicit RayGrid(const Camera& camera);
  Eigen::Vector3d Ray(double u, double v) const;  // COLMAP pixel coordinates
  Eigen::Vector3d Centre(int x, int y) const;     // CameraRayFromImage(camera, (x + 0.5, y + 0.5))

 private:
  int width_ = 0, height_ = 0;
  std::vector<Eigen::Vector2f> xy_;       // (width + 1) x (height + 1)
  std::vector<Eigen::Vector2d> centres_;  // width x height
};

class Renderer {
 public:
  // Both are referenced, not copied: they must outlive the renderer.
  Renderer(const TriangleMesh& mesh, const AlbedoMap& albedo);
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The most rays cast together (RayCaster's packets).
  static constexpr int kPacket = RayCaster::kPacket;

  // The first surface along a ray (refined in double precision), with its normal.
  std::optional<SurfaceHit> Cast(const Eigen::Vector3d& origin,
                                 const Eigen::Vector3d& unit_direction) const;
  // A hit with the normal interpolated from the mesh's vertex normals at its point.
  SurfaceHit WithNormal(const RayHit& hit) const;

  // `rays` must be RayGrid(camera) (built once per camera, reused for every view).
  RenderedView Render(const Camera& camera, const RayGrid& rays, const Rigid3d& cam_from_world,
                      const Rigid3d& rig_from_world, const RenderSettings& settings,
                      std::uint64_t view_id, bool ground_truth) const;

 private:
  struct ViewState;
  struct Span;
  // Pixels x0 .. x0 + count - 1 (count <= 16) of row y, in three steps:
  void RenderSpan(const ViewState& view_state, int x0, int y, int count, RenderedView* view,
                  std::uint64_t* rays) const;
  // (a) the pixel centres along their exact rays: each pixel's gain and offset, and the depth;
  void ShadeCentres(const ViewState& view_state, Span* span, RenderedView* view,
                    std::uint64_t* rays) const;
  // (b) the samples of all the span's pixels, a packet at a time: the sums of radiance and albedo;
  void SampleSpan(const ViewState& view_state, Span* span, std::uint64_t* rays) const;
  // (c) each pixel's signal, its measured value (noise) and the written rgb, linear and albedo.
  void WriteSpan(const ViewState& view_state, const Span& span, RenderedView* view) const;
  // (b) for one packet of samples: each sample's albedo and radiance, with the gain and offset of
  // its pixel's centre, or shaded on its own at a depth edge (or a pixel whose centre misses).
  void ShadeSamples(const ViewState& view_state, const Span& span,
                    const std::optional<RayHit>* hits, const int* pixel_of, int count,
                    Rgb* albedo, Rgb* radiance, std::uint64_t* rays) const;
  // The light reaching each surface point from the visible lights, per channel:
  // sum of I * cos^m(beam) * max(0, n . l) / r^2 * T_c(r).
  void Irradiance(const ViewState& view_state, const SurfaceHit* hits, int count, Rgb* irradiance,
                  std::uint64_t* rays) const;

  RayCaster caster_;  // the scene's mesh
  const AlbedoMap& albedo_;
};

// The exposure that makes a surface of reflectance `albedo` under the rig centre, `distance`
// metres away and facing the camera, give green signal `target`.
double ExposureFor(const RenderSettings& settings, double distance, double albedo = 0.5,
                   double target = 0.45);

}  // namespace benthic
