#include "benthic/matching/stereo_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace benthic {
namespace {

float DepthAt(const DepthMap& map, int x, int y) {
  x = std::clamp(x, 0, map.width - 1);
  y = std::clamp(y, 0, map.height - 1);
  return map.depth[static_cast<std::size_t>(y) * map.width + x];
}

// The four pixels around COLMAP pixel (u, v) (centres at integer + 0.5) and the bilinear
// weights of (u, v) between them.
struct Neighbours {
  float d[4];  // (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)
  double fx, fy;
};

Neighbours Around(const DepthMap& map, double u, double v) {
  const double x = u - 0.5, y = v - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  return {{DepthAt(map, x0, y0), DepthAt(map, x0 + 1, y0), DepthAt(map, x0, y0 + 1),
           DepthAt(map, x0 + 1, y0 + 1)},
          x - x0,
          y - y0};
}

double Bilinear(const Neighbours& n, double tolerance) {
  const auto [lo, hi] = std::minmax({n.d[0], n.d[1], n.d[2], n.d[3]});
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo > tolerance) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (1 - n.fy) * ((1 - n.fx) * n.d[0] + n.fx * n.d[1]) +
         n.fy * ((1 - n.fx) * n.d[2] + n.fx * n.d[3]);
}

// The ground truth seen at COLMAP pixel (u, v), judged against depth z with tolerance `tol`:
// bilinear where the four agree, else the one nearest to z (the pixel straddles an edge).
double TruthNear(const DepthMap& map, double u, double v, double z, double tol) {
  const Neighbours n = Around(map, u, v);
  const double bilinear = Bilinear(n, tol);
  if (std::isfinite(bilinear)) return bilinear;
  double best = std::numeric_limits<double>::quiet_NaN();
  for (float c : n.d) {
    if (std::isfinite(c) && (!std::isfinite(best) || std::abs(c - z) < std::abs(best - z))) best = c;
  }
  return best;
}

}  // namespace

double BilinearDepth(const DepthMap& map, double u, double v, double tolerance) {
  return Bilinear(Around(map, u, v), tolerance);
}

StereoCheck CheckStereoMatches(const StereoGeometry& g, const Keypoints& left,
                               const Keypoints& right, const FeatureMatches& matches,
                               const DepthMap& truth, double disparity_sigma_px, double k) {
  StereoCheck check;
  for (const auto& [i, j] : matches) {
    ++check.matches;
    const Eigen::Vector2d l(left.data[i * left.cols], left.data[i * left.cols + 1]);
    const Eigen::Vector2d r(right.data[j * right.cols], right.data[j * right.cols + 1]);
    const double z = g.Triangulate(l, r).z();
    const double sigma = z * z * disparity_sigma_px / (g.FocalPx() * g.BaselineM());
    const double t = TruthNear(truth, l.x(), l.y(), z, k * sigma);
    if (!std::isfinite(t)) {
      ++check.no_ground_truth;
    } else if (std::isfinite(z) && std::abs(z - t) <= k * sigma) {
      ++check.within;
    }
  }
  return check;
}

}  // namespace benthic
