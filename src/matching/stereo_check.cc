#include "benthic/matching/stereo_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/image/sampling.h"

namespace benthic {
namespace {

// Bilinear between the four when they are all finite and within `tolerance` of each other.
double BilinearIfAgreeing(const Neighbours<float>& n, double tolerance) {
  const auto [lo, hi] = std::minmax({n.value[0], n.value[1], n.value[2], n.value[3]});
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo > tolerance) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return Bilinear(n);
}

// The ground truth seen at COLMAP pixel (u, v), judged against depth z with tolerance `tol`:
// bilinear where the four agree, else the one nearest to z (the pixel straddles an edge).
double TruthNear(const DepthMap& map, double u, double v, double z, double tol) {
  const Neighbours<float> n = NeighboursAt(GridOf(map), {u, v});
  const double bilinear = BilinearIfAgreeing(n, tol);
  if (std::isfinite(bilinear)) return bilinear;
  double best = std::numeric_limits<double>::quiet_NaN();
  for (float c : n.value) {
    if (std::isfinite(c) && (!std::isfinite(best) || std::abs(c - z) < std::abs(best - z))) best = c;
  }
  return best;
}

}  // namespace

double BilinearDepth(const DepthMap& map, double u, double v, double tolerance) {
  return BilinearIfAgreeing(NeighboursAt(GridOf(map), {u, v}), tolerance);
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
