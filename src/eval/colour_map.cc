#include "benthic/eval/colour_map.h"

#include <algorithm>
#include <cmath>

namespace benthic {
namespace {

// blue, cyan, green, yellow, red at 0, 1/4, 1/2, 3/4, 1 of the scale.
const Eigen::Vector3f kRamp[] = {{0.f, 0.f, 1.f}, {0.f, 1.f, 1.f}, {0.f, 1.f, 0.f},
                                 {1.f, 1.f, 0.f}, {1.f, 0.f, 0.f}};
constexpr int kSegments = 4;

}  // namespace

Eigen::Vector3f ErrorColour(double error, double clip) {
  const double ratio = error / clip;  // NaN (no error known) as the top: callers grey it out
  const double t = (std::isnan(ratio) ? 1.0 : std::clamp(ratio, 0.0, 1.0)) * kSegments;
  const int i = std::min(static_cast<int>(std::floor(t)), kSegments - 1);
  const float f = static_cast<float>(t - i);
  return (1 - f) * kRamp[i] + f * kRamp[i + 1];
}

std::vector<LegendStop> ErrorLegend(double clip) {
  std::vector<LegendStop> stops;
  for (int i = 0; i <= kSegments; ++i) stops.push_back({clip * i / kSegments, kRamp[i]});
  return stops;
}

}  // namespace benthic
