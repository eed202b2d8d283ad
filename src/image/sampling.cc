#include "benthic/image/sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/camera/camera.h"

namespace benthic {
namespace {

// The four pixels at columns x0, x1 and rows y0, y1, with the weights fx, fy between them.
template <typename T>
Neighbours<T> Gather(const PixelGrid<T>& g, int x0, int x1, int y0, int y1, double fx, double fy,
                     int channel) {
  return {{g.At(x0, y0, channel), g.At(x1, y0, channel), g.At(x0, y1, channel), g.At(x1, y1, channel)},
          fx,
          fy};
}

}  // namespace

template <typename T>
Neighbours<T> NeighboursAt(const PixelGrid<T>& g, const Eigen::Vector2d& pixel, int channel) {
  const Eigen::Vector2d p = OpenCvFromColmapPixel(pixel);
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
  const auto cx = [&](int x) { return std::clamp(x, 0, g.width - 1); };
  const auto cy = [&](int y) { return std::clamp(y, 0, g.height - 1); };
  // The weights are those of the unclamped cell.
  return Gather(g, cx(x0), cx(x0 + 1), cy(y0), cy(y0 + 1), p.x() - x0, p.y() - y0, channel);
}

template <typename T>
double SampleOrNan(const PixelGrid<T>& g, const Eigen::Vector2d& pixel, int channel) {
  const Eigen::Vector2d p = OpenCvFromColmapPixel(pixel);
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= g.width || y0 + 1 >= g.height) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return Bilinear(Gather(g, x0, x0 + 1, y0, y0 + 1, p.x() - x0, p.y() - y0, channel));
}

template <typename T>
double SampleClamped(const PixelGrid<T>& g, const Eigen::Vector2d& pixel, int channel) {
  const Eigen::Vector2d p = OpenCvFromColmapPixel(pixel);
  const int w = g.width, h = g.height;
  const double x = std::clamp(p.x(), 0.0, w - 1.0), y = std::clamp(p.y(), 0.0, h - 1.0);
  // The cell's corner stays one pixel inside, so that x = width - 1 has weight 1 on the last.
  const int x0 = std::min(static_cast<int>(x), std::max(w - 2, 0));
  const int y0 = std::min(static_cast<int>(y), std::max(h - 2, 0));
  return Bilinear(Gather(g, x0, std::min(x0 + 1, w - 1), y0, std::min(y0 + 1, h - 1), x - x0, y - y0,
                         channel));
}

template Neighbours<float> NeighboursAt(const PixelGrid<float>&, const Eigen::Vector2d&, int);
template Neighbours<unsigned char> NeighboursAt(const PixelGrid<unsigned char>&,
                                                const Eigen::Vector2d&, int);
template double SampleOrNan(const PixelGrid<float>&, const Eigen::Vector2d&, int);
template double SampleOrNan(const PixelGrid<unsigned char>&, const Eigen::Vector2d&, int);
template double SampleClamped(const PixelGrid<float>&, const Eigen::Vector2d&, int);
template double SampleClamped(const PixelGrid<unsigned char>&, const Eigen::Vector2d&, int);

}  // namespace benthic
