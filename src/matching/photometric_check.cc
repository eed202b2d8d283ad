#include "benthic/matching/photometric_check.h"

#include <cmath>

#include "benthic/image/sampling.h"

namespace benthic {
namespace {

constexpr double kStep = 0.25;  // disparity step of the search (px)

// Normalised cross correlation of two equally long sample lists; -1 when flat or incomplete.
double Ncc(const std::vector<double>& a, const std::vector<double>& b) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) return -1;
    sa += a[i];
    sb += b[i];
    saa += a[i] * a[i];
    sbb += b[i] * b[i];
    sab += a[i] * b[i];
  }
  const double n = static_cast<double>(a.size());
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  if (va <= 1e-9 || vb <= 1e-9) return -1;
  return (sab - sa * sb / n) / std::sqrt(va * vb);
}

}  // namespace

FeatureMatches CheckPhotometric(const StereoGeometry& g, const GreyImage8& left,
                                const GreyImage8& right, const std::vector<RectifiedPoint>& lp,
                                const std::vector<RectifiedPoint>& rp, const RowOffset& offset,
                                const FeatureMatches& matches, const PhotometricCheck& c) {
  if (!c.enabled) return matches;
  const PixelGrid<unsigned char> lg = GridOf(left), rg = GridOf(right);
  const int r = c.radius_px;
  const int steps = static_cast<int>(std::round(c.search_px / kStep));
  FeatureMatches kept;
  std::vector<double> a, b;
  std::vector<double> score(2 * steps + 1);
  for (const auto& [i, j] : matches) {
    const RectifiedPoint& p = lp[i];
    const double disparity = p.column - rp[j].column;
    const double right_row = p.row - offset.At(p);
    a.clear();
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) a.push_back(SampleOrNan(lg, g.LeftPixel(p.row + dy, p.column + dx)));
    }
    int best = -1;
    for (int k = -steps; k <= steps; ++k) {
      const double d = disparity + k * kStep;
      b.clear();
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          b.push_back(SampleOrNan(rg, g.RightPixel(right_row + dy, p.column - d + dx)));
        }
      }
      score[k + steps] = Ncc(a, b);
      if (best < 0 || score[k + steps] > score[best]) best = k + steps;
    }
    if (score[best] < c.min_ncc) continue;
    double peak = best - steps;
    if (best > 0 && best < 2 * steps) {
      const double s0 = score[best - 1], s1 = score[best], s2 = score[best + 1];
      const double curvature = s0 - 2 * s1 + s2;
      if (curvature < 0) peak += 0.5 * (s0 - s2) / curvature;
    }
    if (std::abs(peak * kStep) <= c.max_offset_px) kept.push_back({i, j});
  }
  return kept;
}

}  // namespace benthic
