#pragma once
// Exact synthetic inputs for the PatchMatch tests: textured planes (optionally bounded to a
// half-space) seen by PINHOLE cameras around a reference. Each pixel's grey value is the texture
// where the ray through its centre first meets a plane, so the true depth and normal of every
// reference pixel are known exactly.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "benthic/mvs/patchmatch.h"

namespace benthic::testing {

struct ScenePlane {
  Eigen::Vector3d point, normal;  // world
  bool bounded = false;           // when set, only where world x < max_x
  double max_x = 0;
};

// Smooth 3D value noise, three octaves, values in about [0.1, 0.9]; `cell` is the finest
// octave's lattice spacing (metres).
inline double Texture(const Eigen::Vector3d& p, double cell) {
  auto lattice = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ull ^
                      static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4full ^
                      static_cast<std::uint64_t>(k) * 0x165667b19e3779f9ull;
    h = (h ^ (h >> 31)) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 29;
    return static_cast<double>(h >> 11) / 9007199254740992.0;
  };
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  double value = 0, amplitude = 0.5, total = 0;
  for (int octave = 0; octave < 3; ++octave) {
    const Eigen::Vector3d q = p / (cell * (1 << octave)) + Eigen::Vector3d::Constant(17.0 * octave);
    const Eigen::Vector3d f = q.array().floor();
    const Eigen::Vector3d t = q - f;
    const auto i = static_cast<std::int64_t>(f.x()), j = static_cast<std::int64_t>(f.y()),
               k = static_cast<std::int64_t>(f.z());
    double v = 0;
    for (int c = 0; c < 8; ++c) {
      const int a = c & 1, b = (c >> 1) & 1, d = (c >> 2) & 1;
      const double w = (a ? smooth(t.x()) : 1 - smooth(t.x())) *
                       (b ? smooth(t.y()) : 1 - smooth(t.y())) *
                       (d ? smooth(t.z()) : 1 - smooth(t.z()));
      v += w * lattice(i + a, j + b, k + d);
    }
    value += amplitude * v;
    total += amplitude;
    amplitude *= 0.5;
  }
  return 0.1 + 0.8 * value / total;
}

// A camera at `centre` looking at `target`, image rows going towards world +y.
inline Rigid3d LookAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r.row(0) = x;
  r.row(1) = y;
  r.row(2) = z;
  const Eigen::Quaterniond q(r);
  return Rigid3d(q, -(q * centre));
}

inline Camera PinholeCamera(int width, int height, double focal) {
  Camera c;
  c.model = CameraModel::kPinhole;
  c.width = width;
  c.height = height;
  c.params = {focal, focal, width / 2.0, height / 2.0};
  return c;
}

// What a reference pixel sees: depth (NaN: nothing) and normal (camera coordinates, facing it).
struct TruePixel {
  double depth = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
};

inline TruePixel Cast(const std::vector<ScenePlane>& planes, const MvsView& view, double px,
                      double py) {
  const Camera& c = view.camera;
  const Eigen::Vector3d ray((px - c.Cx()) / c.Fx(), (py - c.Cy()) / c.Fy(), 1);
  const Eigen::Matrix3d world_from_cam = view.cam_from_world.rotation.conjugate().toRotationMatrix();
  const Eigen::Vector3d origin = view.cam_from_world.Inverse().translation;
  const Eigen::Vector3d direction = world_from_cam * ray;
  TruePixel best;
  for (const ScenePlane& plane : planes) {
    const double along = plane.normal.dot(direction);
    if (std::abs(along) < 1e-12) continue;
    const double s = plane.normal.dot(plane.point - origin) / along;  // = depth, ray.z = 1
    const Eigen::Vector3d x = origin + s * direction;
    if (s <= 0 || (plane.bounded && x.x() >= plane.max_x)) continue;
    if (!std::isnan(best.depth) && s >= best.depth) continue;
    best.depth = s;
    best.world = x;
    Eigen::Vector3d n = view.cam_from_world.rotation * plane.normal;
    best.normal = n.dot(ray) > 0 ? -n : n;
  }
  return best;
}

inline MvsView RenderView(const std::vector<ScenePlane>& planes, const Camera& camera,
                          const Rigid3d& cam_from_world, double cell) {
  MvsView view;
  view.camera = camera;
  view.cam_from_world = cam_from_world;
  view.width = camera.width;
  view.height = camera.height;
  view.grey.assign(static_cast<std::size_t>(camera.width) * camera.height, 0.5f);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const TruePixel t = Cast(planes, view, x + 0.5, y + 0.5);
      if (!std::isnan(t.depth)) {
        view.grey[static_cast<std::size_t>(y) * camera.width + x] =
            static_cast<float>(Texture(t.world, cell));
      }
    }
  }
  return view;
}

// A reference camera at the origin looking along +z and `sources` cameras on a circle of radius
// `baseline` around it, all looking at (0, 0, target_depth); the planes rendered into each, the
// reference's true depths, `seed_count` seeds from it and the depth range with a margin.
struct PlaneScene {
  std::vector<ScenePlane> planes;
  std::vector<MvsView> views;  // [0] the reference
  std::vector<TruePixel> truth;  // per reference pixel
  PatchMatchProblem problem;

  PlaneScene(std::vector<ScenePlane> scene_planes, int width, int height, double focal,
             int sources, double baseline, double target_depth, int seed_count)
      : planes(std::move(scene_planes)) {
    const Camera camera = PinholeCamera(width, height, focal);
    const double cell = 2.5 * target_depth / focal;  // about 2.5 pixels
    const Eigen::Vector3d target(0, 0, target_depth);
    views.push_back(RenderView(planes, camera, LookAt({0, 0, 0}, target), cell));
    for (int s = 0; s < sources; ++s) {
      const double angle = 2 * M_PI * s / sources + 0.3;
      const Eigen::Vector3d centre(baseline * std::cos(angle), baseline * std::sin(angle), 0);
      views.push_back(RenderView(planes, camera, LookAt(centre, target), cell));
    }
    double low = 1e9, high = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        truth.push_back(Cast(planes, views[0], x + 0.5, y + 0.5));
        if (!std::isnan(truth.back().depth)) {
          low = std::min(low, truth.back().depth);
          high = std::max(high, truth.back().depth);
        }
      }
    }
    std::mt19937 rng(7);
    for (int k = 0; k < seed_count; ++k) {
      const TruePixel& t = truth[rng() % truth.size()];
      if (!std::isnan(t.depth)) problem.seeds.push_back(t.world);
    }
    problem.depth_min = static_cast<float>(0.8 * low);
    problem.depth_max = static_cast<float>(1.25 * high);
    Wire(0);
  }

  // Every view but the reference with its own exposure (grey * gain + offset, clamped to
  // [0, 1]) and Gaussian noise of `sigma`.
  void Degrade(double sigma, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0, sigma);
    for (std::size_t v = 0; v < views.size(); ++v) {
      const double gain = v == 0 ? 1 : 0.7 + 0.15 * static_cast<double>(v);
      const double offset = v == 0 ? 0 : 0.05 * (static_cast<double>(v % 2) - 0.5);
      for (float& g : views[v].grey) {
        g = static_cast<float>(std::clamp(g * gain + offset + noise(rng), 0.0, 1.0));
      }
    }
  }

  // The problem with view `reference` as the reference and all others as sources.
  void Wire(int reference) {
    problem.reference = &views[reference];
    problem.sources.clear();
    for (std::size_t v = 0; v < views.size(); ++v) {
      if (static_cast<int>(v) != reference) problem.sources.push_back(&views[v]);
    }
  }
};

}  // namespace benthic::testing
