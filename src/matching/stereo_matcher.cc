#include "benthic/matching/stereo_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "benthic/core/error.h"
#include "benthic/matching/descriptor_distance.h"

namespace benthic {
namespace {

// Keypoints without a shape (scale 0) pass both.
bool Coarse(const RectifiedPoint& a, const RectifiedPoint& b, double max_scale) {
  return a.scale > max_scale || b.scale > max_scale;
}

bool SameShape(const RectifiedPoint& a, const RectifiedPoint& b, double max_log_scale,
               double max_angle) {
  if (a.scale <= 0 || b.scale <= 0) return true;
  if (std::abs(std::log(a.scale / b.scale)) > max_log_scale) return false;
  return std::abs(std::remainder(a.angle - b.angle, 2 * M_PI)) <= max_angle;
}

}  // namespace

FeatureMatches MatchStereo(const std::vector<RectifiedPoint>& left, const Descriptors& ld,
                           const std::vector<RectifiedPoint>& right, const Descriptors& rd,
                           const StereoBand& band, StereoFilterCounts* counts) {
  StereoFilterCounts tally;
  Ensure(ld.rows == static_cast<int>(left.size()) && rd.rows == static_cast<int>(right.size()),
         "MatchStereo: keypoints and descriptors differ in number");
  Ensure(ld.rows == 0 || ld.cols == kDescriptorLength, "MatchStereo: descriptors are not SIFT's");
  Ensure(rd.rows == 0 || rd.cols == kDescriptorLength, "MatchStereo: descriptors are not SIFT's");
  // Right keypoints by rectified row, for the band search.
  std::vector<int> by_row(right.size());
  std::iota(by_row.begin(), by_row.end(), 0);
  std::sort(by_row.begin(), by_row.end(), [&](int a, int b) { return right[a].row < right[b].row; });
  std::vector<float> rows(by_row.size());
  for (std::size_t k = 0; k < by_row.size(); ++k) rows[k] = right[by_row[k]].row;

  constexpr int kNone = -1;
  constexpr int kFar = std::numeric_limits<int>::max();
  std::vector<int> best_left_of_right(right.size(), kNone);
  std::vector<int> best_ssd_of_right(right.size(), kFar);
  std::vector<int> best(left.size(), kNone);
  std::vector<int> ssd1(left.size(), kFar), ssd2(left.size(), kFar);
  const float bw = static_cast<float>(band.band_px);
  const double max_log_scale = std::log(band.max_scale_ratio);
  const double max_angle = band.max_angle_deg * M_PI / 180;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const RectifiedPoint& p = left[i];
    const float row = p.row - static_cast<float>(band.offset.At(p));  // where the match must be
    const auto first = std::lower_bound(rows.begin(), rows.end(), row - bw);
    for (auto it = first; it != rows.end() && *it <= row + bw; ++it) {
      const int j = by_row[it - rows.begin()];
      const double disparity = p.column - right[j].column;
      if (disparity < band.min_disparity || disparity > band.max_disparity) continue;
      const int ssd = DescriptorSsd(&ld.data[i * kDescriptorLength], &rd.data[j * kDescriptorLength]);
      if (ssd < ssd1[i]) {
        ssd2[i] = ssd1[i];
        ssd1[i] = ssd;
        best[i] = j;
      } else if (ssd < ssd2[i]) {
        ssd2[i] = ssd;
      }
      if (ssd < best_ssd_of_right[j]) {
        best_ssd_of_right[j] = ssd;
        best_left_of_right[j] = static_cast<int>(i);
      }
    }
  }
  const double max_ssd = SsdFromUnitDistance(band.max_distance);
  const double ratio2 = band.ratio * band.ratio;
  FeatureMatches matches;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const int j = best[i];
    if (j == kNone || ssd1[i] > max_ssd) continue;
    if (ssd2[i] != kFar && ssd1[i] >= ratio2 * ssd2[i]) continue;
    if (band.mutual && best_left_of_right[j] != static_cast<int>(i)) continue;
    ++tally.candidates;
    if (Coarse(left[i], right[j], band.max_scale_px)) {
      ++tally.coarse;
    } else if (!SameShape(left[i], right[j], max_log_scale, max_angle)) {
      ++tally.shape;
    } else {
      matches.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  }
  if (band.gradient.enabled) {
    const std::size_t before = matches.size();
    matches = FilterByDisparityGradient(matches, left, right, band.gradient);
    tally.gradient = static_cast<int>(before - matches.size());
  }
  tally.kept = static_cast<int>(matches.size());
  if (counts) *counts = tally;
  return matches;
}

StereoFilterCounts& StereoFilterCounts::operator+=(const StereoFilterCounts& o) {
  candidates += o.candidates;
  coarse += o.coarse;
  shape += o.shape;
  gradient += o.gradient;
  photometric += o.photometric;
  kept += o.kept;
  return *this;
}

FeatureMatches FilterByDisparityGradient(const FeatureMatches& matches,
                                         const std::vector<RectifiedPoint>& left,
                                         const std::vector<RectifiedPoint>& right,
                                         const DisparityGradient& g) {
  // Matches binned in cells of the radius: neighbours are in the 3 x 3 cells around.
  const double cell = g.radius_px;
  std::map<std::pair<long, long>, std::vector<std::size_t>> grid;
  const auto key = [&](const RectifiedPoint& p) {
    return std::make_pair(static_cast<long>(std::floor(p.column / cell)),
                          static_cast<long>(std::floor(p.row / cell)));
  };
  std::vector<double> disparity(matches.size());
  for (std::size_t m = 0; m < matches.size(); ++m) {
    const auto& [i, j] = matches[m];
    disparity[m] = left[i].column - right[j].column;
    grid[key(left[i])].push_back(m);
  }
  FeatureMatches kept;
  const double r2 = g.radius_px * g.radius_px;
  for (std::size_t m = 0; m < matches.size(); ++m) {
    const RectifiedPoint& p = left[matches[m].first];
    const auto [cx, cy] = key(p);
    int near = 0, agree = 0;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (std::size_t n : it->second) {
          if (n == m) continue;
          const RectifiedPoint& q = left[matches[n].first];
          const double d2 = (p.column - q.column) * (p.column - q.column) + (p.row - q.row) * (p.row - q.row);
          if (d2 > r2 || d2 == 0) continue;
          ++near;
          agree += std::abs(disparity[m] - disparity[n]) < g.limit * std::sqrt(d2);
        }
      }
    }
    if (near >= g.min_neighbours && 2 * agree >= near) kept.push_back(matches[m]);
  }
  return kept;
}

}  // namespace benthic
