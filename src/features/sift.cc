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

// OpenCV keeps an extremum at contrast threshold t when its response (the refined |DoG|)
// times the layers per octave reaches t (float arithmetic, as in its adjustLocalExtrema).
bool KeptAt(const cv::KeyPoint& k, int octave_layers, double threshold) {
  return k.response * static_cast<float>(octave_layers) >= static_cast<float>(threshold);
}

// SIFT at one contrast threshold: the keypoints and their descriptors (rows), OpenCV's cap
// applied (it keeps ties with the last).
void RunSift(const cv::Mat& grey, const SiftOptions& o, double threshold,
             std::vector<cv::KeyPoint>& keypoints, cv::Mat& descriptors) {
  auto sift = cv::SIFT::create(o.max_features, o.octave_layers, threshold, o.edge_threshold,
                               o.sigma, CV_32F);
  keypoints.clear();
  if (o.upright) {
    sift->detect(grey, keypoints);
    MakeUpright(keypoints);
    sift->compute(grey, keypoints, descriptors);
  } else {
    sift->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  }
}

// The keypoints that reach `threshold`, at most max_features, strongest first, in COLMAP's
// layout.
FeatureSet Convert(const std::vector<cv::KeyPoint>& keypoints, const cv::Mat& descriptors,
                   const SiftOptions& o, double threshold) {
  FeatureSet out;
  out.keypoints.cols = 6;
  out.descriptors.cols = 128;
  out.contrast_threshold = threshold;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    if (KeptAt(keypoints[i], o.octave_layers, threshold)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keypoints[a].response > keypoints[b].response;
  });
  // retainBest keeps every keypoint tied with the last one; the limit is a limit.
  std::size_t n = order.size();
  if (o.max_features > 0) n = std::min<std::size_t>(n, o.max_features);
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

}  // namespace

std::vector<double> AdaptiveContrastThresholds(double lowest) {
  std::vector<double> steps;
  for (double t = kAdaptiveContrastStart; t > lowest * (1 + 1e-9); t /= std::sqrt(2.0)) {
    steps.push_back(t);
  }
  steps.push_back(std::min(lowest, kAdaptiveContrastStart));
  return steps;
}

FeatureSet ExtractSift(const GreyImage8& image, const SiftOptions& o) {
  Ensure(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height,
         "ExtractSift: image size does not match its pixels");
  const double first = o.contrast_threshold > 0 ? o.contrast_threshold : kAdaptiveContrastStart;
  if (image.pixels.empty()) return Convert({}, cv::Mat(), o, first);
  const cv::Mat grey(image.height, image.width, CV_8UC1,
                     const_cast<unsigned char*>(image.pixels.data()));
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  RunSift(grey, o, first, keypoints, descriptors);
  const int target = o.max_features > 0 ? std::min(o.target_features, o.max_features)
                                        : o.target_features;
  if (o.contrast_threshold > 0 || static_cast<int>(keypoints.size()) >= target) {
    return Convert(keypoints, descriptors, o, first);
  }
  // Adaptive, short of the target at 0.04: one run at the lowest threshold holds the extrema of
  // every step (those of a higher threshold are the ones whose response reaches it), so each
  // step's count is read from it, and the first step that reaches the target is kept.
  const double lowest = std::min(o.min_contrast_threshold, kAdaptiveContrastStart);
  RunSift(grey, o, lowest, keypoints, descriptors);
  for (double threshold : AdaptiveContrastThresholds(lowest)) {
    const auto reached = std::count_if(keypoints.begin(), keypoints.end(), [&](const auto& k) {
      return KeptAt(k, o.octave_layers, threshold);
    });
    if (reached >= target || threshold == lowest) {
      return Convert(keypoints, descriptors, o, threshold);
    }
  }
  return Convert(keypoints, descriptors, o, lowest);  // not reached: the last step is `lowest`
}

}  // namespace benthic
