#pragma once
// The images of the dense stage: a view's picture as RGB floats (the stored values scaled to
// [0, 1], not linearised), its undistorted copy (the
// workspace's images/), and its grey levels (what matching compares).
#include <string>
#include <vector>

#include "benthic/camera/camera.h"

namespace benthic {

struct DenseView;
class Image;

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // R G B per pixel, [0, 1], rows top to bottom
};

// An image's pixels as RGB (a grey image's level in all three; a fourth channel dropped).
RgbImage RgbOf(const Image& image);

// Reads a view's image (DenseView::source_path) as RGB (a grey image's level in all three).
// BadInput naming the file when it cannot be decoded or its size is not its camera's.
RgbImage ReadViewImage(const DenseView& view);

// `source` (an image of `source_camera`) resampled into the undistorted `pinhole` camera
// (bilinear; black where the pinhole pixel's ray falls outside the source image).
RgbImage UndistortImage(const RgbImage& source, const Camera& source_camera,
                        const Camera& pinhole);

// Rec. 601 luma of each pixel (0.299 R + 0.587 G + 0.114 B).
std::vector<float> GreyOf(const RgbImage& image);

// Writes an 8-bit copy atomically (the format follows the extension; JPEG at quality 95).
void WriteRgb8(const std::string& path, const RgbImage& image);

}  // namespace benthic
