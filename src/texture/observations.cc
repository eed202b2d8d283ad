// Step 2 of texture.h: the views of each face (observations.h).
#include "benthic/texture/observations.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "benthic/geometry/ray_caster.h"
#include "benthic/image/sampling.h"

namespace benthic {
namespace {

constexpr double kOcclusionTolerance = 1e-4;  // of the ray's length
constexpr double kCornerTestArea = 4;         // pixels: larger faces are tested at their corners
constexpr double kGradientFloor = 0.002;      // added to the mean gradient (plain faces)
constexpr int kMaxSubdivision = 8;
constexpr int kLocks = 4096;

// Mean |grad| of the grey image by central differences (one-sided at the border).
std::vector<float> GradientMagnitude(const RgbImage& image) {
  const std::vector<float> grey = GreyOf(image);
  const int w = image.width, h = image.height;
  std::vector<float> g(grey.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto at = [&](int xx, int yy) {
        return grey[static_cast<std::size_t>(std::clamp(yy, 0, h - 1)) * w + std::clamp(xx, 0, w - 1)];
      };
      const float gx = 0.5f * (at(x + 1, y) - at(x - 1, y));
      const float gy = 0.5f * (at(x, y + 1) - at(x, y - 1));
      g[static_cast<std::size_t>(y) * w + x] = std::sqrt(gx * gx + gy * gy);
    }
  }
  return g;
}

// Barycentric sample positions over a face whose projection covers `area` pixels.
std::vector<Eigen::Vector3d> SampleWeights(double area) {
  const int k = area < kCornerTestArea ? 1
                                       : std::clamp(static_cast<int>(std::ceil(std::sqrt(area) / 2)),
                                                    1, kMaxSubdivision);
  std::vector<Eigen::Vector3d> w;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; i + j < k; ++j) {
      const double a = (i + 1.0 / 3) / k, b = (j + 1.0 / 3) / k;
      w.emplace_back(1 - a - b, a, b);
      if (i + j + 1 < k) {
        const double c = (i + 2.0 / 3) / k, d = (j + 2.0 / 3) / k;
        w.emplace_back(1 - c - d, c, d);
      }
    }
  }
  return w;
}

struct ViewPass {
  const TriangleMesh& mesh;
  const FaceGeometry& geometry;
  const RayCaster& caster;
  const ObservationOptions& options;
  double min_cos;
};

bool Unblocked(const RayCaster& caster, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  return length > 0 && !caster.Occluded(from, d / length, (1 - kOcclusionTolerance) * length);
}

// What view `v` sees of face `f` (whose corners project to `px`), if it sees it.
std::optional<FaceObservation> Observe(const ViewPass& pass, const ViewFrame& frame, int v, int f,
                                       const std::array<Eigen::Vector2d, 3>& px,
                                       const PixelGrid<float>& rgb, const PixelGrid<float>& grad) {
  const Eigen::Vector3d& c = pass.geometry.centroids[f];
  const Eigen::Vector3d to_camera = frame.centre - c;
  const double range = to_camera.norm();
  // Either side: the ray test below rejects the far side of a closed surface, and a mesh
  // oriented the other way round is textured all the same.
  const double cos_incidence = std::abs(pass.geometry.normals[f].dot(to_camera)) / range;
  if (!(cos_incidence >= pass.min_cos)) return std::nullopt;
  const double area = 0.5 * std::abs((px[1] - px[0]).x() * (px[2] - px[0]).y() -
                                     (px[1] - px[0]).y() * (px[2] - px[0]).x());
  if (!Unblocked(pass.caster, frame.centre, c)) return std::nullopt;
  if (area > kCornerTestArea) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d corner = 0.8 * pass.mesh.vertices[pass.mesh.faces[f][k]] + 0.2 * c;
      if (!Unblocked(pass.caster, frame.centre, corner)) return std::nullopt;
    }
  }
  FaceObservation o;
  o.view = v;
  o.area_px = static_cast<float>(area);
  o.range = static_cast<float>(range);
  o.cos_incidence = static_cast<float>(cos_incidence);
  const Eigen::Vector3d in_camera = frame.InCamera(c);
  o.cos_axis = static_cast<float>(in_camera.z() / in_camera.norm());
  o.pixel = ImageFromCamera(frame.field.camera(), in_camera).cast<float>();
  double gradient = 0;
  Eigen::Vector3d colour = Eigen::Vector3d::Zero();
  const std::vector<Eigen::Vector3d> weights = SampleWeights(area);
  for (const Eigen::Vector3d& w : weights) {
    const Eigen::Vector2d p = w[0] * px[0] + w[1] * px[1] + w[2] * px[2];
    for (int ch = 0; ch < 3; ++ch) {
      colour[ch] += std::pow(std::max(0.0, SampleClamped(rgb, p, ch)), pass.options.gamma);
    }
    gradient += SampleClamped(grad, p);
  }
  const double n = static_cast<double>(weights.size());
  o.colour = (colour / n).cast<float>();
  o.quality = static_cast<float>(pass.options.data_term == "area"
                                     ? area
                                     : area * (gradient / n + kGradientFloor));
  return o;
}

// Keeps the face's list at `cap` best views (every view when `cap` is 0).
void Keep(std::vector<FaceObservation>& list, const FaceObservation& o, std::size_t cap) {
  if (cap == 0 || list.size() < cap) {
    list.push_back(o);
    return;
  }
  auto worst = std::min_element(list.begin(), list.end(), [](const auto& a, const auto& b) {
    return a.quality < b.quality;
  });
  if (worst->quality < o.quality) *worst = o;
}

}  // namespace

ViewFrame::ViewFrame(const DenseView& view)
    : field(view.source_camera),
      rotation(view.cam_from_world.rotation.toRotationMatrix()),
      translation(view.cam_from_world.translation),
      centre(CentreOf(view.cam_from_world)) {}

FaceObservations ObserveFaces(const TriangleMesh& mesh, const FaceGeometry& geometry,
                              const std::vector<DenseView>& views, const ViewImageLoader& load,
                              const ObservationOptions& options, ProgressSink& progress) {
  const RayCaster caster(mesh);
  const ViewPass pass{mesh, geometry, caster, options,
                      std::cos(options.max_view_angle_deg * M_PI / 180.0)};
  const std::size_t faces = mesh.faces.size();
  FaceObservations result;
  result.faces.resize(faces);
  std::vector<char> keeps_all(faces, 0);
  const std::size_t stride = std::max<std::size_t>(1, faces / std::max(1, options.fit_faces));
  for (std::size_t f = 0; options.fit_faces > 0 && f < faces; f += stride) {
    keeps_all[f] = 1;
    result.fit_faces.push_back(static_cast<int>(f));
  }
  std::vector<std::mutex> locks(kLocks);
  std::atomic<std::size_t> pairs{0};
  Progress report(progress, "texture", "visibility", views.size());
  tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t vi) {
    const DenseView& view = views[vi];
    const ViewFrame frame(view);
    const RgbImage image = load(view);
    const std::vector<float> gradient = GradientMagnitude(image);
    const PixelGrid<float> rgb{image.pixels.data(), image.width, image.height, 3};
    const PixelGrid<float> grad{gradient.data(), image.width, image.height, 1};
    std::vector<Eigen::Vector2d> px(mesh.vertices.size());
    std::vector<char> inside(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      inside[i] = frame.field.Contains(frame.InCamera(mesh.vertices[i]), &px[i]);
    }
    std::size_t seen = 0;
    for (std::size_t f = 0; f < faces; ++f) {
      const Eigen::Vector3i& t = mesh.faces[f];
      if (!inside[t[0]] || !inside[t[1]] || !inside[t[2]]) continue;
      const auto o = Observe(pass, frame, static_cast<int>(vi), static_cast<int>(f),
                             {px[t[0]], px[t[1]], px[t[2]]}, rgb, grad);
      if (!o) continue;
      ++seen;
      std::lock_guard<std::mutex> lock(locks[f % kLocks]);
      Keep(result.faces[f], *o, keeps_all[f] ? 0 : static_cast<std::size_t>(options.max_views));
    }
    pairs += seen;
    report.Advance();
  });
  report.Finish();
  result.visible_pairs = pairs;
  tbb::parallel_for(std::size_t{0}, faces, [&](std::size_t f) {
    auto& list = result.faces[f];
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.quality != b.quality ? a.quality > b.quality : a.view < b.view;
    });
  });
  return result;
}

}  // namespace benthic
