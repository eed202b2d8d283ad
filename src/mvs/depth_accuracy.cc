#include "benthic/mvs/depth_accuracy.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "benthic/core/error.h"

namespace benthic {

DepthMap TrueDepthInView(const Camera& pinhole, const DepthMap& truth, const Camera& source) {
  Ensure(truth.width == source.width && truth.height == source.height,
         "TrueDepthInView: the truth is not of its camera's size");
  DepthMap out;
  out.width = pinhole.width;
  out.height = pinhole.height;
  out.depth.assign(static_cast<std::size_t>(out.width) * out.height, std::nanf(""));
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const Eigen::Vector2d p =
          ImageFromCamera(source, CameraRayFromImage(pinhole, {x + 0.5, y + 0.5}));
      const int u = static_cast<int>(std::floor(p.x())), v = static_cast<int>(std::floor(p.y()));
      if (u < 0 || v < 0 || u >= truth.width || v >= truth.height) continue;
      const float t = truth.depth[static_cast<std::size_t>(v) * truth.width + u];
      if (std::isfinite(t) && t > 0) out.depth[static_cast<std::size_t>(y) * out.width + x] = t;
    }
  }
  return out;
}

DepthAccuracy CompareWithTrueDepth(const DepthMap& estimate, const Camera& pinhole,
                                   const DepthMap& truth, const Camera& source, int border) {
  Ensure(estimate.width == pinhole.width && estimate.height == pinhole.height,
         "CompareWithTrueDepth: the estimate is not of its camera's size");
  const DepthMap resampled = TrueDepthInView(pinhole, truth, source);
  DepthAccuracy a;
  std::vector<double> errors;
  for (int y = border; y < estimate.height - border; ++y) {
    for (int x = border; x < estimate.width - border; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * estimate.width + x;
      const float t = resampled.depth[k];
      if (!std::isfinite(t)) continue;
      ++a.true_pixels;
      const float e = estimate.depth[k];
      if (!std::isfinite(e)) continue;
      errors.push_back(std::abs(e - t) / t);
    }
  }
  a.estimated = errors.size();
  if (a.true_pixels > 0) a.completeness = static_cast<double>(a.estimated) / a.true_pixels;
  if (errors.empty()) return a;
  double sum = 0;
  std::size_t within = 0;
  for (const double e : errors) sum += e, within += e <= 0.01 ? 1 : 0;
  a.mean_relative = sum / errors.size();
  a.within_1_percent = static_cast<double>(within) / errors.size();
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  a.median_relative = errors[errors.size() / 2];
  return a;
}

}  // namespace benthic
