// Thumbnails: an image reduced by a box filter (report/rasters.h).
#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"
#include "benthic/image/image.h"
#include "benthic/report/rasters.h"

namespace benthic {
namespace {

// The source span [a, b) of output pixel i along an axis of `from` pixels reduced to `to`.
struct Footprint {
  double a, b;
};
Footprint Span(int i, int from, int to) {
  const double ratio = static_cast<double>(from) / to;
  return {i * ratio, (i + 1) * ratio};
}

}  // namespace

RgbRaster Thumbnail(const Image& image, int width) {
  if (image.Width() <= 0 || image.Height() <= 0 || width <= 0) {
    throw InternalError("Thumbnail: an empty image or size");
  }
  const int w = std::min(width, image.Width());
  const int h = std::max(1, static_cast<int>(std::lround(static_cast<double>(image.Height()) *
                                                         w / image.Width())));
  const int channels = image.Channels();
  const std::vector<float>& pixels = image.Pixels();
  RgbRaster out{w, h, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(w) * h, 0)};
  for (int y = 0; y < h; ++y) {
    const Footprint fy = Span(y, image.Height(), h);
    for (int x = 0; x < w; ++x) {
      const Footprint fx = Span(x, image.Width(), w);
      double sum[3] = {0, 0, 0}, weight = 0;
      for (int sy = static_cast<int>(fy.a); sy < std::min<double>(fy.b, image.Height()); ++sy) {
        const double wy = std::min<double>(sy + 1, fy.b) - std::max<double>(sy, fy.a);
        for (int sx = static_cast<int>(fx.a); sx < std::min<double>(fx.b, image.Width()); ++sx) {
          const double wxy = wy * (std::min<double>(sx + 1, fx.b) - std::max<double>(sx, fx.a));
          const float* p = &pixels[(static_cast<std::size_t>(sy) * image.Width() + sx) * channels];
          for (int c = 0; c < 3; ++c) sum[c] += wxy * p[channels >= 3 ? c : 0];
          weight += wxy;
        }
      }
      std::uint8_t* q = &out.rgb[3 * (static_cast<std::size_t>(y) * w + x)];
      for (int c = 0; c < 3; ++c) {
        q[c] = static_cast<std::uint8_t>(std::lround(std::clamp(sum[c] / weight, 0.0, 1.0) * 255));
      }
    }
  }
  return out;
}

}  // namespace benthic
