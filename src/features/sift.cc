#include "benthic/features/sift.h"

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "benthic/camera/camera.h"
#include "benthic/core/error.h"

namespace benthic {
namespace {

// OpenCV 4.6's SIFT builds its first octave by doubling the image with cv::resize, whose
// pixel-centre convention puts upsampled pixel x at source position x / 2 - 0.25; the keypoint
// positions it reports leave out that -0.25, so every keypoint of every octave sits a quarter
// pixel right of and below the feature (OpenCV 4.8 added enable_precise_upscale for this).
// Measured by the blob test in tests/features/sift_test.cc.
constexpr float kOpenCvUpscaleShift = 0.25f;

// One row of keypoints in COLMAP's 6-column layout.
void AppendKeypoint(const cv::KeyPoint& k, std::vector<float>& out) {
  const double scale = k.size / 2.0;
  const double angle = k.angle * M_PI / 180.0;
  const double c = scale * std::cos(angle);
  const double s = scale * std::sin(angle);
  // To COLMAP pixels (the one conversion's offset), less the upscaling bias.
  const float shift = static_cast<float>(kColmapPixelOffset) - kOpenCvUpscaleShift;
  out.insert(out.end(), {k.pt.x + shift, k.pt.y + shift, static_cast<float>(c),
                         static_cast<float>(-s), static_cast<float>(s), static_cast<float>(c)});
}

// OpenCV's float descriptor (unit length x 512 after SIFT's clipping) to COLMAP's bytes.
void AppendDescriptor(const float* d, bool root_sift, std::vector<std::uint8_t>& out) {
  float v[128];
  if (root_sift) {
    float l1 = 0;
    for (int i = 0; i < 128; ++i) l1 += std::abs(d[i]);
    l1 = std::max(l1, 1e-12f);
    for (int i = 0; i < 128; ++i) v[i] = 512.0f * std::sqrt(std::abs(d[i]) / l1);
  } else {
    float l2 = 0;
    for (int i = 0; i < 128; ++i) l2 += d[i] * d[i];
    const float scale = 512.0f / std::max(std::sqrt(l2), 1e-12f);
    for (int i = 0; i < 128; ++i) v[i] = d[i] * scale;
  }
  for (int i = 0; i < 128; ++i) {
    out.push_back(static_cast<std::uint8_t>(std::min(255.0f, std::round(v[i]))));
  }
}

// Upright mode: every keypoint at angle 0; the copies SIFT makes for extra orientations of one
// location collapse into one.
void MakeUpright(std::vector<cv::KeyPoint>& keypoints) {
  for (auto& k : keypoints) k.angle = 0;
  std::sort(keypoints.begin(), keypoints.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    if (a.pt.x != b.pt.x) return a.pt.x < b.pt.x;
    if (a.pt.y != b.pt.y) return a.pt.y < b.pt.y;
    return a.size > b.size;
  });
  keypoints.erase(std::unique(keypoints.begin(), keypoints.end(),
                              [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
                                return a.pt == b.pt && a.size == b.size;
                              }),
                  keypoints.end());
}

}  // namespace

FeatureSet ExtractSift(const GreyImage8& image, const SiftOptions& o) {
  Ensure(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height,
         "ExtractSift: image size does not match its pixels");
  FeatureSet out;
  out.keypoints.cols = 6;
  out.descriptors.cols = 128;
  if (image.pixels.empty()) return out;
  const cv::Mat grey(image.height, image.width, CV_8UC1,
                     const_cast<unsigned char*>(image.pixels.data()));
  auto sift = cv::SIFT::create(o.max_features, o.octave_layers, o.contrast_threshold,
                               o.edge_threshold, o.sigma, CV_32F);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  if (o.upright) {
    sift->detect(grey, keypoints);
    MakeUpright(keypoints);
    sift->compute(grey, keypoints, descriptors);
  } else {
    sift->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  }
  // retainBest keeps every keypoint tied with the last one; the limit is a limit.
  std::size_t n = keypoints.size();
  if (o.max_features > 0) n = std::min<std::size_t>(n, o.max_features);
  std::vector<std::size_t> order(keypoints.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keypoints[a].response > keypoints[b].response;
  });
  out.keypoints.data.reserve(n * 6);
  out.descriptors.data.reserve(n * 128);
  for (std::size_t i = 0; i < n; ++i) {
    AppendKeypoint(keypoints[order[i]], out.keypoints.data);
    AppendDescriptor(descriptors.ptr<float>(static_cast<int>(order[i])), o.root_sift,
                     out.descriptors.data);
  }
  out.keypoints.rows = out.descriptors.rows = static_cast<int>(n);
  return out;
}

}  // namespace benthic
