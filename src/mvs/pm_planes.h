#pragma once
// PatchMatch's state and plane geometry (mvs-internal): a plane per reference pixel as a depth
// along the optical axis at the pixel's centre and a unit normal in camera coordinates, the
// pinhole intrinsics of one pyramid level, and each pixel's own random stream.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace benthic::pm {

// PINHOLE intrinsics in COLMAP's pixel convention (pixel (x, y) has its centre at
// (x + 0.5, y + 0.5)).
struct Pinhole {
  float fx = 1, fy = 1, cx = 0, cy = 0;

  // The ray (z = 1) through the centre of pixel (x, y).
  Eigen::Vector3f Ray(int x, int y) const {
    return {(static_cast<float>(x) + 0.5f - cx) / fx, (static_cast<float>(y) + 0.5f - cy) / fy, 1.f};
  }
};

// The planes of one level, one entry per pixel (index y * width + x), and the cost of each.
struct PlaneField {
  int width = 0, height = 0;
  std::vector<float> depth, nx, ny, nz, cost;

  PlaneField() = default;
  PlaneField(int w, int h)
      : width(w), height(h), depth(Size()), nx(Size()), ny(Size()), nz(Size()), cost(Size()) {}
  std::size_t Size() const { return static_cast<std::size_t>(width) * height; }
  Eigen::Vector3f Normal(std::size_t i) const { return {nx[i], ny[i], nz[i]}; }
  void Set(std::size_t i, float d, const Eigen::Vector3f& n, float c) {
    depth[i] = d;
    nx[i] = n.x();
    ny[i] = n.y();
    nz[i] = n.z();
    cost[i] = c;
  }
};

// The depth at which the plane through `point` with normal `normal` meets `ray` (z = 1); NaN
// when the ray runs along the plane.
inline float PlaneDepthOnRay(const Eigen::Vector3f& point, const Eigen::Vector3f& normal,
                             const Eigen::Vector3f& ray) {
  const float along = normal.dot(ray);
  return along == 0 ? NAN : normal.dot(point) / along;
}

// Whether `normal` faces the camera along `ray` at most `max_incidence` off it: the cosine of
// the angle between -normal and the ray is at least `min_cos`.
inline bool Faces(const Eigen::Vector3f& normal, const Eigen::Vector3f& ray, float min_cos) {
  return -normal.dot(ray) >= min_cos * ray.norm();
}

// splitmix64: a counter-based stream, so each pixel's draws depend only on its seed words.
class PixelRng {
 public:
  PixelRng(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c)
      : state_(Mix(Mix(Mix(seed ^ 0x9e3779b97f4a7c15ull) ^ a) ^ (b << 32 ^ c))) {}

  // Uniform in [0, 1).
  float Uniform() { return static_cast<float>(Next() >> 40) * (1.f / 16777216.f); }
  // Uniform in [-1, 1).
  float Symmetric() { return 2.f * Uniform() - 1.f; }

 private:
  static std::uint64_t Mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t Next() { return Mix(state_ += 0x9e3779b97f4a7c15ull); }
  std::uint64_t state_;
};

// A random depth, uniform in inverse depth over [depth_min, depth_max] (even in disparity).
inline float RandomDepth(PixelRng& rng, float depth_min, float depth_max) {
  const float a = 1 / depth_max, b = 1 / depth_min;
  return 1 / (a + (b - a) * rng.Uniform());
}

// A random normal facing the camera along `ray`: uniform on the cap of directions within
// acos(min_cos) of -ray.
inline Eigen::Vector3f RandomNormal(PixelRng& rng, const Eigen::Vector3f& ray, float min_cos) {
  const Eigen::Vector3f axis = -ray.normalized();
  const Eigen::Vector3f helper = std::abs(axis.x()) < 0.9f ? Eigen::Vector3f::UnitX()
                                                           : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = axis.cross(helper).normalized(), v = axis.cross(u);
  const float cos_t = 1 - (1 - min_cos) * rng.Uniform();
  const float sin_t = std::sqrt(std::max(0.f, 1 - cos_t * cos_t));
  const float phi = 6.2831853f * rng.Uniform();
  return cos_t * axis + sin_t * (std::cos(phi) * u + std::sin(phi) * v);
}

}  // namespace benthic::pm
