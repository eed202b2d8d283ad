#include "benthic/mvs/dense_image.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "benthic/core/error.h"
#include "benthic/image/image.h"
#include "benthic/image/image_io.h"
#include "benthic/mvs/workspace.h"

namespace benthic {

RgbImage ReadViewImage(const DenseView& view) {
  const ExpectedSize size{view.source_camera.width, view.source_camera.height,
                          "its camera (" + view.name + " in the sparse model)",
                          "the model was made"};
  return RgbOf(ReadImage(view.source_path, &size));
}

RgbImage RgbOf(const Image& image) {
  RgbImage rgb{image.Width(), image.Height(), {}};
  const int c = image.Channels();
  const std::size_t n = static_cast<std::size_t>(rgb.width) * rgb.height;
  rgb.pixels.resize(3 * n);
  const std::vector<float>& in = image.Pixels();
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) rgb.pixels[3 * i + k] = in[c * i + (c >= 3 ? k : 0)];
  }
  return rgb;
}

RgbImage UndistortImage(const RgbImage& source, const Camera& source_camera,
                        const Camera& pinhole) {
  cv::Mat map_x(pinhole.height, pinhole.width, CV_32F), map_y(pinhole.height, pinhole.width, CV_32F);
  for (int y = 0; y < pinhole.height; ++y) {
    for (int x = 0; x < pinhole.width; ++x) {
      const Eigen::Vector3d ray = CameraRayFromImage(pinhole, {x + 0.5, y + 0.5});
      const Eigen::Vector2d p = OpenCvFromColmapPixel(ImageFromCamera(source_camera, ray));
      map_x.at<float>(y, x) = static_cast<float>(p.x());
      map_y.at<float>(y, x) = static_cast<float>(p.y());
    }
  }
  const cv::Mat in(source.height, source.width, CV_32FC3, const_cast<float*>(source.pixels.data()));
  RgbImage out{pinhole.width, pinhole.height, {}};
  out.pixels.resize(3 * static_cast<std::size_t>(out.width) * out.height);
  cv::Mat result(out.height, out.width, CV_32FC3, out.pixels.data());
  cv::remap(in, result, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

std::vector<float> GreyOf(const RgbImage& image) {
  std::vector<float> grey(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const float* p = &image.pixels[3 * i];
    grey[i] = 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
  }
  return grey;
}

void WriteRgb8(const std::string& path, const RgbImage& image) {
  std::vector<std::uint8_t> bytes(image.pixels.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<std::uint8_t>(std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255));
  }
  WriteImage8(path, bytes.data(), image.width, image.height, 3);
}

}  // namespace benthic
