#pragma once
// Exact inputs for the texturing tests: a square board z = 0 (a regular grid of triangles) with
// a known smooth colour, seen by cameras above it whose images are rendered by hand: each
// pixel's colour is the board's colour where the ray through its centre meets it (encoded with
// gamma 2.2, as a camera records it), optionally with a per-view gain and offset (exposure
// differences: seams to level) or through the water model of water/water.h.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "benthic/geometry/triangle_mesh.h"
#include "benthic/texture/texture_atlas.h"
#include "benthic/mvs/workspace.h"
#include "benthic/texture/texture_input.h"
#include "benthic/water/water.h"

namespace benthic::testing {

constexpr double kGamma = 2.2;

// The board's linear colour at (x, y): smooth, every channel in [0.1, 0.7].
inline Eigen::Vector3d BoardAlbedo(double x, double y) {
  return {0.4 + 0.25 * std::sin(5 * x + 1), 0.35 + 0.2 * std::cos(4 * y),
          0.3 + 0.15 * std::sin(3 * x + 4 * y)};
}

// The board [0, size]^2 at z = 0 as an n x n grid of squares, two triangles each, normals up.
inline TriangleMesh Board(double size, int n) {
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) mesh.vertices.emplace_back(size * i / n, size * j / n, 0.0);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.faces.emplace_back(a, b, d);
      mesh.faces.emplace_back(a, d, c);
    }
  }
  return mesh;
}

// A camera at `centre` looking straight down (-z): image x along world +x, image y along -y.
inline DenseView DownView(int index, const Eigen::Vector3d& centre, int width, int height,
                          double focal) {
  DenseView v;
  v.image_id = ImageId(index + 1);
  v.name = "view" + std::to_string(index) + ".png";
  Camera c;
  c.camera_id = CameraId(1);
  c.model = CameraModel::kPinhole;
  c.width = width;
  c.height = height;
  c.params = {focal, focal, width / 2.0, height / 2.0};
  v.source_camera = c;
  v.camera = c;
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // rows: camera x, y, z in the world
  const Eigen::Quaterniond q(r);
  v.cam_from_world = Rigid3d(q, -(q * centre));
  return v;
}

struct Shot {
  double gain = 1, offset = 0;         // applied to the encoded value (an exposure change)
  const WaterProperties* water = nullptr;  // through the water, lights at the camera: see below
};

// The view's image of the board (outside it: black). With water, the linear value is
// rho cos(theta) / d^2 exp(-2 eta d) + B (1 - exp(-eta d)), the model texturing inverts
// (texture/water_compensation.h) with F = 1 and no vignetting of the veil... times `gain`.
inline RgbImage RenderBoard(const DenseView& v, double size, const Shot& shot = {}) {
  const Camera& c = v.source_camera;
  RgbImage image{c.width, c.height, std::vector<float>(3 * c.width * c.height, 0.f)};
  const Rigid3d world_from_cam = v.cam_from_world.Inverse();
  const Eigen::Vector3d centre = world_from_cam.translation;
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const Eigen::Vector3d ray =
          (world_from_cam.rotation * CameraRayFromImage(c, {x + 0.5, y + 0.5})).normalized();
      const double t = -centre.z() / ray.z();
      const Eigen::Vector3d p = centre + t * ray;
      if (p.x() < 0 || p.y() < 0 || p.x() > size || p.y() > size) continue;
      Eigen::Vector3d linear = BoardAlbedo(p.x(), p.y());
      if (shot.water) {
        const double cos_theta = -ray.z();
        const double cos_axis = (v.cam_from_world.rotation * ray).z();
        for (int k = 0; k < 3; ++k) {
          const double eta = shot.water->attenuation[k];
          linear[k] = linear[k] * cos_theta / (t * t) * std::exp(-2 * eta * t) +
                      std::pow(cos_axis, 4) * shot.water->backscatter[k] * (1 - std::exp(-eta * t));
        }
      }
      for (int k = 0; k < 3; ++k) {
        const double encoded = std::pow(std::max(0.0, linear[k]), 1 / kGamma);
        image.pixels[3 * (y * c.width + x) + k] = static_cast<float>(shot.gain * encoded + shot.offset);
      }
    }
  }
  return image;
}

// A board of `size` metres, `n` x `n` squares, and the views over it with their shots; the
// loader renders each view's image by hand.
struct BoardScene {
  double size = 1.0;
  TriangleMesh mesh;
  std::vector<DenseView> views;
  std::vector<Shot> shots;

  explicit BoardScene(double board_size = 1.0, int n = 10) : size(board_size), mesh(Board(board_size, n)) {}
  void Add(const DenseView& view, const Shot& shot = {}) {
    views.push_back(view);
    shots.push_back(shot);
  }
  ViewImageLoader Loader() const {
    return [this](const DenseView& v) { return RenderBoard(v, size, shots[v.image_id.value - 1]); };
  }
};

// The atlas texel under texture coordinates `uv` (nearest), [0, 1].
inline Eigen::Vector3d TexelAt(const Atlas& atlas, int texture, const Eigen::Vector2f& uv) {
  const Atlas::Texture& t = atlas.textures[texture];
  const int x = std::clamp(static_cast<int>(uv.x() * t.width), 0, t.width - 1);
  const int y = std::clamp(static_cast<int>((1 - uv.y()) * t.height), 0, t.height - 1);
  const std::uint8_t* p = &t.rgb[3 * (static_cast<std::size_t>(y) * t.width + x)];
  return Eigen::Vector3d(p[0], p[1], p[2]) / 255.0;
}

}  // namespace benthic::testing
