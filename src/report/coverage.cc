// The coverage map: points seen from above, coloured by their number of views
// (report/rasters.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/image/image_io.h"
#include "benthic/report/rasters.h"

namespace benthic {

void WriteRaster(const std::string& path, const RgbRaster& raster) {
  WriteImage8(path, raster.rgb.data(), raster.width, raster.height, 3);
}

Eigen::Vector3f ViewsColour(int views) {
  // 1 .. 9 and 10+: dark red, red, orange, amber, yellow, yellow-green, green, teal, blue, navy.
  static const Eigen::Vector3f kRamp[kViewsColours] = {
      {0.50f, 0.00f, 0.05f}, {0.84f, 0.15f, 0.16f}, {0.96f, 0.43f, 0.26f},
      {0.99f, 0.68f, 0.38f}, {1.00f, 0.88f, 0.55f}, {0.85f, 0.94f, 0.55f},
      {0.40f, 0.74f, 0.39f}, {0.10f, 0.60f, 0.56f}, {0.19f, 0.45f, 0.73f},
      {0.15f, 0.20f, 0.55f}};
  if (views <= 0) return {0.6f, 0.6f, 0.6f};
  return kRamp[std::min(views, kViewsColours) - 1];
}

RgbRaster CoverageRaster(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& views,
                         const TopView& view, int long_side, std::size_t max_points) {
  const std::size_t n = points.size();
  const std::size_t step = std::max<std::size_t>(1, (n + max_points - 1) / std::max<std::size_t>(1, max_points));
  std::vector<Eigen::Vector2d> screen;
  std::vector<int> kept_views;
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = -min;
  for (std::size_t i = 0; i < n; i += step) {
    screen.push_back(view.Screen(points[i]));
    kept_views.push_back(i < views.size() ? views[i] : 0);
    min = min.cwiseMin(screen.back());
    max = max.cwiseMax(screen.back());
  }
  if (screen.empty()) min = max = Eigen::Vector2d::Zero();
  const ScreenFit fit = FitScreen(min, max, long_side, 8);
  RgbRaster raster{fit.width, fit.height, {}};
  raster.rgb.assign(3 * static_cast<std::size_t>(fit.width) * fit.height, 255);
  std::vector<int> most(static_cast<std::size_t>(fit.width) * fit.height, -1);
  const int radius = screen.size() < 20000 ? 1 : 0;
  for (std::size_t i = 0; i < screen.size(); ++i) {
    const Eigen::Vector2d p = fit.Pixel(screen[i]);
    const int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
    for (int y = cy - radius; y <= cy + radius; ++y) {
      for (int x = cx - radius; x <= cx + radius; ++x) {
        if (x < 0 || y < 0 || x >= fit.width || y >= fit.height) continue;
        int& m = most[static_cast<std::size_t>(y) * fit.width + x];
        m = std::max(m, kept_views[i]);
      }
    }
  }
  for (std::size_t k = 0; k < most.size(); ++k) {
    if (most[k] < 0) continue;
    const Eigen::Vector3f c = ViewsColour(most[k]);
    for (int ch = 0; ch < 3; ++ch) raster.rgb[3 * k + ch] = static_cast<std::uint8_t>(std::lround(c[ch] * 255));
  }
  return raster;
}

}  // namespace benthic
