#pragma once
// Bilinear sampling of an image at a sub-pixel position: the one bilinear formula and the one
// sampler of benthic, for 8-bit grey images, float images with channels and depth maps alike.
//
// Positions are in COLMAP's pixel convention (the centre of the top-left pixel is (0.5, 0.5)),
// as keypoints and projections are; the sampler turns them into OpenCV's (centres at integers,
// pixel (x, y) at (x, y)) with camera/camera.h's OpenCvFromColmapPixel, the one conversion.
// There a position (x, y) lies between the pixels x0 = floor(x), x0 + 1 and y0 = floor(y),
// y0 + 1, with weights fx = x - x0 and fy = y - y0:
//   value = (1 - fy) ((1 - fx) v(x0, y0) + fx v(x0 + 1, y0)) + fy ((1 - fx) v(x0, y0 + 1) + fx v(x0 + 1, y0 + 1))
// Near the border a caller chooses what it needs: NaN (no value: SampleOrNan), the position
// clamped into the rectangle of pixel centres (SampleClamped), or the four pixels themselves
// with their indices clamped (NeighboursAt, for callers that judge the four, e.g. at depth
// edges).
#include <Eigen/Core>
#include <cstddef>

#include "benthic/image/depth_map.h"
#include "benthic/image/image.h"

namespace benthic {

// A read-only view of interleaved samples, rows top to bottom: channel c of pixel (x, y) is
// pixels[(y * width + x) * channels + c]. T is float or unsigned char (instantiated for both).
template <typename T>
struct PixelGrid {
  const T* pixels = nullptr;
  int width = 0;
  int height = 0;
  int channels = 1;

  T At(int x, int y, int channel = 0) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + channel];
  }
};

inline PixelGrid<float> GridOf(const Image& image) {
  return {image.Pixels().data(), image.Width(), image.Height(), image.Channels()};
}
inline PixelGrid<unsigned char> GridOf(const GreyImage8& image) {
  return {image.pixels.data(), image.width, image.height, 1};
}
inline PixelGrid<float> GridOf(const DepthMap& map) { return {map.depth.data(), map.width, map.height, 1}; }

// The formula above, for numbers or for Eigen vectors (e.g. a grid of rays).
template <typename V>
V BilinearBlend(const V& v00, const V& v10, const V& v01, const V& v11, double fx, double fy) {
  return (1 - fy) * ((1 - fx) * v00 + fx * v10) + fy * ((1 - fx) * v01 + fx * v11);
}

// The four pixels around a position and its weights between them.
template <typename T>
struct Neighbours {
  T value[4];  // (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)
  double fx = 0, fy = 0;
};

template <typename T>
double Bilinear(const Neighbours<T>& n) {
  return BilinearBlend<double>(n.value[0], n.value[1], n.value[2], n.value[3], n.fx, n.fy);
}

// The four pixels around COLMAP position `pixel`, their indices clamped to the image (beyond
// the border the border pixels repeat; the weights are not clamped).
template <typename T>
Neighbours<T> NeighboursAt(const PixelGrid<T>& grid, const Eigen::Vector2d& pixel, int channel = 0);

// Bilinear at COLMAP position `pixel`; NaN when one of the four pixels is outside the image
// (less than half a pixel from the border, or beyond it).
template <typename T>
double SampleOrNan(const PixelGrid<T>& grid, const Eigen::Vector2d& pixel, int channel = 0);

// Bilinear at COLMAP position `pixel` moved to the nearest point of the rectangle of pixel
// centres [0.5, width - 0.5] x [0.5, height - 0.5]: the border pixels' value beyond it.
template <typename T>
double SampleClamped(const PixelGrid<T>& grid, const Eigen::Vector2d& pixel, int channel = 0);

}  // namespace benthic
