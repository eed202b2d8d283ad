#include "pm_cost.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "benthic/core/error.h"
#include "benthic/image/sampling.h"

namespace benthic::pm {
namespace {

constexpr float kMinVariance = 1e-6f;  // weighted grey variance below which NCC is noise
constexpr int kSampleBlock = 8;  // windows are padded to whole 8-float vectors
constexpr float kNoView = 1e30f;  // a view that does not see the window's centre

int Clamp(int v, int low, int high) { return v < low ? low : (v > high ? high : v); }

}  // namespace

PlaneCost::PlaneCost(const Level& level, const std::vector<Rigid3d>& src_from_ref,
                     const PatchMatchOptions& options,
                     const std::vector<const DepthMap*>& source_maps)
    : reference_(&level.reference.image),
      camera_(level.reference.camera),
      top_views_(std::min<int>(options.top_views, static_cast<int>(level.sources.size()))),
      geometric_(!source_maps.empty()),
      geometric_weight_(static_cast<float>(options.geometric_weight)),
      geometric_max_error_(static_cast<float>(options.geometric_max_error)) {
  Ensure(level.sources.size() == src_from_ref.size() && level.sources.size() <= kMaxViews,
         "PatchMatch: one pose per source, at most 32 sources");
  Ensure(source_maps.empty() || source_maps.size() == level.sources.size(),
         "PatchMatch: one depth map entry per source");
  Ensure(options.window_radius <= kMaxWindowRadius, "PatchMatch: window radius above 10");
  for (std::size_t v = 0; v < level.sources.size(); ++v) {
    views_.push_back(MakeSourceTerms(level.reference, level.sources[v], src_from_ref[v]));
    tables_.push_back(MakeBilinearTable(level.sources[v].image));
    if (geometric_) views_.back().depth = source_maps[v];
  }
  MakeWindow(options);
}

void PlaneCost::MakeWindow(const PatchMatchOptions& options) {
  // Grey values are in [0, 1], so a squared difference is too: the colour weight as a table.
  const double colour_factor = -0.5 / (options.sigma_colour * options.sigma_colour);
  for (int i = 0; i <= kColourSteps; ++i) {
    colour_weight_[i] = static_cast<float>(std::exp(colour_factor * i / kColourSteps));
  }
  const int r = options.window_radius, step = options.window_step;
  const double spatial_factor = -0.5 / (options.sigma_spatial * options.sigma_spatial);
  const auto add = [this](int dx, int dy, float spatial) {
    offset_x_.push_back(dx);
    offset_y_.push_back(dy);
    step_x_.push_back(static_cast<float>(dx));
    step_y_.push_back(static_cast<float>(dy));
    spatial_.push_back(spatial);
  };
  for (int dy = -r; dy <= r; dy += step) {
    for (int dx = -r; dx <= r; dx += step) {
      add(dx, dy, static_cast<float>(std::exp(spatial_factor * (dx * dx + dy * dy))));
    }
  }
  while (offset_x_.size() % kSampleBlock != 0) add(0, 0, 0);  // weight 0: whole vectors only
  count_ = static_cast<int>(offset_x_.size());
}

void PlaneCost::Prepare(int x, int y, RefWindow* window) const {
  window->x = x;
  window->y = y;
  const int w = reference_->width, h = reference_->height;
  const float* pixels = reference_->pixels.data();
  const float centre = pixels[static_cast<std::size_t>(y) * w + x];
  float* value = window->centred;  // the grey values, until centred below
  float* weight = window->weight;
  float sum = 0;
  for (int i = 0; i < count_; ++i) {
    const int xi = Clamp(x + offset_x_[i], 0, w - 1), yi = Clamp(y + offset_y_[i], 0, h - 1);
    value[i] = pixels[static_cast<std::size_t>(yi) * w + xi];
    const float d = value[i] - centre;
    const float d2 = d * d < 1.f ? d * d : 1.f;
    weight[i] = spatial_[i] * colour_weight_[static_cast<int>(d2 * kColourSteps + 0.5f)];
    sum += weight[i];
  }
  float mean = 0;
  for (int i = 0; i < count_; ++i) {
    weight[i] /= sum;
    mean += weight[i] * value[i];
  }
  float variance = 0;
  for (int i = 0; i < count_; ++i) {
    const float d = value[i] - mean;
    variance += weight[i] * d * d;
    value[i] = weight[i] * d;
  }
  window->variance = variance;
  window->textured = variance > kMinVariance;
}

namespace {

// View costs kept in ascending order, with their views.
struct SortedCosts {
  int count = 0;
  float cost[kMaxViews];
  int view[kMaxViews];

  void Insert(float c, int v) {
    int i = count++;
    for (; i > 0 && cost[i - 1] > c; --i) {
      cost[i] = cost[i - 1];
      view[i] = view[i - 1];
    }
    cost[i] = c;
    view[i] = v;
  }
  float Sum(int k) const {
    float sum = 0;
    for (int i = 0; i < k; ++i) sum += cost[i];
    return sum;
  }
};

}  // namespace

float PlaneCost::Evaluate(const RefWindow& window, float depth, const Eigen::Vector3f& normal,
                          float bound) const {
  if (!window.textured) return kNoCost;
  SortedCosts seen;  // the views that see the centre so far
  const int n = static_cast<int>(views_.size());
  for (int v = 0; v < n; ++v) {
    const float c = ViewCost(window, v, depth, normal);
    if (c < kNoView) seen.Insert(c, v);
    // Each view still to come costs at least 0, so at least `need` of these are in the best
    // top_views: their sum over top_views bounds the plane's cost from below.
    const int need = top_views_ - (n - 1 - v);
    if (need > 0 && seen.count >= need && v + 1 < n &&
        seen.Sum(need) >= bound * static_cast<float>(top_views_)) {
      return bound;
    }
  }
  if (seen.count == 0) return kNoCost;
  const int k = std::min(top_views_, seen.count);
  return seen.Sum(k) / static_cast<float>(k);
}

float PlaneCost::EvaluateAll(const RefWindow& window, float depth, const Eigen::Vector3f& normal,
                             ViewSet* best) const {
  best->count = 0;
  if (!window.textured) return kNoCost;
  SortedCosts seen;
  for (int v = 0; v < static_cast<int>(views_.size()); ++v) {
    const float c = ViewCost(window, v, depth, normal);
    if (c < kNoView) seen.Insert(c, v);
  }
  if (seen.count == 0) return kNoCost;
  best->count = std::min(top_views_, seen.count);
  for (int i = 0; i < best->count; ++i) best->index[i] = seen.view[i];
  return seen.Sum(best->count) / static_cast<float>(best->count);
}

float PlaneCost::EvaluateOn(const RefWindow& window, float depth, const Eigen::Vector3f& normal,
                            const ViewSet& views, float bound) const {
  if (!window.textured || views.count == 0) return kNoCost;
  const float limit = bound * static_cast<float>(views.count);
  float sum = 0;
  for (int i = 0; i < views.count; ++i) {
    const float c = ViewCost(window, views.index[i], depth, normal);
    sum += c < kNoView ? c : kNoCost;
    if (sum >= limit && i + 1 < views.count) return bound;
  }
  return sum / static_cast<float>(views.count);
}

float PlaneCost::ViewCost(const RefWindow& window, int index, float depth,
                          const Eigen::Vector3f& normal) const {
  const SourceTerms& view = views_[index];
  const Eigen::Vector3f pixel(static_cast<float>(window.x) + 0.5f,
                              static_cast<float>(window.y) + 0.5f, 1.f);
  const Eigen::Vector3f centre = view.a * pixel + view.b / depth;
  if (!(centre.z() > 0)) return kNoView;
  const float u = centre.x() / centre.z(), v = centre.y() / centre.z();
  const GreyImage& image = *view.image;
  if (!(u >= 0 && u <= static_cast<float>(image.width) && v >= 0 &&
        v <= static_cast<float>(image.height))) {
    return kNoView;
  }
  const float rho = depth * normal.dot(camera_.Ray(window.x, window.y));
  const float mx = normal.x() / (camera_.fx * rho), my = normal.y() / (camera_.fy * rho);
  const Eigen::Vector3f step_x = view.a.col(0) + view.b * mx;
  const Eigen::Vector3f step_y = view.a.col(1) + view.b * my;
  float cost = 1 - Ncc(window, tables_[index], centre.data(), step_x.data(), step_y.data());
  if (geometric_) cost += geometric_weight_ * ReprojectionError(window, view, centre.data());
  return cost;
}

__attribute__((target_clones("avx2", "default")))
float PlaneCost::Ncc(const RefWindow& window, const BilinearTable& image, const float* centre,
                     const float* step_x, const float* step_y) const {
  // 1. Each sample's source position: its bilinear patch and the fractions within it.
  alignas(32) int index[kMaxSamples];
  alignas(32) float wx[kMaxSamples];
  alignas(32) float wy[kMaxSamples];
  const int n = count_;
  const int width = image.width;
  const float* sx = step_x_.data();
  const float* sy = step_y_.data();
  const float max_x = static_cast<float>(width) - 1.001f;
  const float max_y = static_cast<float>(image.height) - 1.001f;
  const float c0 = centre[0], c1 = centre[1], c2 = centre[2];
  const float x0 = step_x[0], x1 = step_x[1], x2 = step_x[2];
  const float y0 = step_y[0], y1 = step_y[1], y2 = step_y[2];
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const float inverse = 1.f / (c2 + sx[i] * x2 + sy[i] * y2);
    float x = (c0 + sx[i] * x0 + sy[i] * y0) * inverse - 0.5f;  // OpenCV's convention
    float y = (c1 + sx[i] * x1 + sy[i] * y1) * inverse - 0.5f;
    x = x > 0.f ? x : 0.f;  // NaN goes to 0 too
    y = y > 0.f ? y : 0.f;
    x = x < max_x ? x : max_x;
    y = y < max_y ? y : max_y;
    const int ix = static_cast<int>(x), iy = static_cast<int>(y);
    wx[i] = x - static_cast<float>(ix);
    wy[i] = y - static_cast<float>(iy);
    index[i] = 4 * (iy * width + ix);
  }
  // 2. The patches (the one loop the compiler cannot vectorise without gathers).
  alignas(32) float patch[4 * kMaxSamples];
  const float* table = image.coefficients.data();
  for (int i = 0; i < n; ++i) std::memcpy(&patch[4 * i], table + index[i], 4 * sizeof(float));
  // 3. The samples and the weighted sums.
  const float* weight = window.weight;
  const float* centred = window.centred;
  float sum = 0, sum_squares = 0, covariance = 0;
#pragma omp simd reduction(+ : sum, sum_squares, covariance)
  for (int i = 0; i < n; ++i) {
    const float* p = &patch[4 * i];
    const float sample = p[0] + wx[i] * p[1] + wy[i] * (p[2] + wx[i] * p[3]);
    const float ws = weight[i] * sample;
    sum += ws;
    sum_squares += ws * sample;
    covariance += centred[i] * sample;
  }
  const float variance = sum_squares - sum * sum;
  if (!(variance > kMinVariance)) return -1;  // a flat source window matches nothing
  const float ncc = covariance / std::sqrt(window.variance * variance);
  return std::clamp(ncc, -1.f, 1.f);
}

float PlaneCost::ReprojectionError(const RefWindow& window, const SourceTerms& view,
                                   const float* centre) const {
  const DepthMap* map = view.depth;
  if (map == nullptr) return geometric_max_error_;
  const float u = centre[0] / centre[2], v = centre[1] / centre[2];
  const int ix = static_cast<int>(u), iy = static_cast<int>(v);
  if (ix < 0 || iy < 0 || ix >= map->width || iy >= map->height) return geometric_max_error_;
  // Bilinear between the four depths around (exact on a plane), else the pixel's own (at a
  // depth edge or the border).
  float source_depth = static_cast<float>(SampleOrNan(GridOf(*map), Eigen::Vector2d(u, v)));
  if (std::isnan(source_depth)) {
    source_depth = map->depth[static_cast<std::size_t>(iy) * map->width + ix];
  }
  if (!(source_depth > 0)) return geometric_max_error_;
  const Pinhole& s = view.camera;
  const Eigen::Vector3f in_source(source_depth * (u - s.cx) / s.fx,
                                  source_depth * (v - s.cy) / s.fy, source_depth);
  const Eigen::Vector3f back = view.ref_from_src_rotation * in_source + view.ref_from_src_translation;
  if (!(back.z() > 0)) return geometric_max_error_;
  const float ex = camera_.fx * back.x() / back.z() + camera_.cx - (window.x + 0.5f);
  const float ey = camera_.fy * back.y() / back.z() + camera_.cy - (window.y + 0.5f);
  return std::min(std::sqrt(ex * ex + ey * ey), geometric_max_error_);
}

}  // namespace benthic::pm
