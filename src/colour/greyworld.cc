#include "benthic/colour/greyworld.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "benthic/core/error.h"
#include "benthic/image/image.h"
#include "benthic/water/water.h"

namespace benthic {
namespace {

constexpr double kTinyStd = 1e-6;  // below this a channel is treated as constant

int Bin(float v) {
  return std::clamp(static_cast<int>(v * (ChannelStats::kBins - 1) + 0.5f), 0,
                    ChannelStats::kBins - 1);
}

double BinValue(int bin) { return static_cast<double>(bin) / (ChannelStats::kBins - 1); }

// Mean and std of the histogram between its trim and 1 - trim quantiles.
std::pair<double, double> TrimmedMoments(const std::vector<std::int64_t>& h, std::int64_t count,
                                         double trim) {
  const double cut = trim * static_cast<double>(count);
  double below = 0, n = 0, sum = 0, sum2 = 0;
  for (int b = 0; b < ChannelStats::kBins; ++b) {
    const double in_bin = static_cast<double>(h[b]);
    // The part of this bin that lies between the two cuts.
    const double keep = std::clamp(std::min(below + in_bin, count - cut) - std::max(below, cut),
                                   0.0, in_bin);
    below += in_bin;
    n += keep;
    sum += keep * BinValue(b);
    sum2 += keep * BinValue(b) * BinValue(b);
  }
  if (n <= 0) return {0.0, 0.0};
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean))};
}

}  // namespace

ChannelStats::ChannelStats() {
  for (auto& h : histogram_) h.assign(kBins, 0);
}

void ChannelStats::Add(const Image& image, const StatsOptions& options) {
  Ensure(image.Channels() >= 3, "ChannelStats::Add needs a colour image");
  const int w = image.Width(), h = image.Height(), ch = image.Channels();
  const int bx = options.robust ? static_cast<int>(options.border * w) : 0;
  const int by = options.robust ? static_cast<int>(options.border * h) : 0;
  const float saturation = static_cast<float>(options.saturation);
  const float* pixels = image.Pixels().data();
  for (int y = by; y < h - by; ++y) {
    for (int x = bx; x < w - bx; ++x) {
      const float* p = pixels + (static_cast<std::size_t>(y) * w + x) * ch;
      if (options.robust && (p[0] >= saturation || p[1] >= saturation || p[2] >= saturation)) {
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        sum_[c] += p[c];
        sum2_[c] += static_cast<double>(p[c]) * p[c];
      }
      if (options.robust) {  // only robust statistics read the histogram
        for (int c = 0; c < 3; ++c) ++histogram_[c][Bin(p[c])];
      }
      ++count_;
    }
  }
}

void ChannelStats::Merge(const ChannelStats& other) {
  count_ += other.count_;
  for (int c = 0; c < 3; ++c) {
    sum_[c] += other.sum_[c];
    sum2_[c] += other.sum2_[c];
    for (int b = 0; b < kBins; ++b) histogram_[c][b] += other.histogram_[c][b];
  }
}

double ChannelStats::Mean(int c, const StatsOptions& options) const {
  if (count_ == 0) return 0.0;
  if (options.robust) return TrimmedMoments(histogram_[c], count_, options.trim).first;
  return sum_[c] / count_;
}

double ChannelStats::Std(int c, const StatsOptions& options) const {
  if (count_ == 0) return 0.0;
  if (options.robust) return TrimmedMoments(histogram_[c], count_, options.trim).second;
  const double mean = sum_[c] / count_;
  return std::sqrt(std::max(0.0, sum2_[c] / count_ - mean * mean));
}

ColourTransform GreyworldTransform(const ChannelStats& stats, const StatsOptions& options,
                                   double target_mean, double target_std) {
  // The common spread: the target, or the widest channel's when that is wider, so that the
  // correction never lowers the contrast.
  double spread = target_std;
  for (int c = 0; c < 3; ++c) spread = std::max(spread, stats.Std(c, options));
  ColourTransform t;
  for (int c = 0; c < 3; ++c) {
    const double mean = stats.Mean(c, options), std = stats.Std(c, options);
    t[c].gain = std > kTinyStd ? spread / std : 1.0;
    t[c].offset = target_mean - t[c].gain * mean;
  }
  return t;
}

ColourTransform WhiteBalanceTransform(const ChannelStats& stats, const StatsOptions& options) {
  const double grey = (stats.Mean(0, options) + stats.Mean(1, options) + stats.Mean(2, options)) / 3;
  ColourTransform t;
  for (int c = 0; c < 3; ++c) {
    const double mean = stats.Mean(c, options);
    t[c].gain = mean > kTinyStd ? grey / mean : 1.0;
    t[c].offset = 0.0;
  }
  return t;
}

void ApplyTransform(const ColourTransform& t, Image& image) {
  const int ch = image.Channels();
  std::vector<float>& pixels = image.Pixels();
  const std::size_t n = pixels.size() / ch;
  const float gain[3] = {float(t[0].gain), float(t[1].gain), float(t[2].gain)};
  const float offset[3] = {float(t[0].offset), float(t[1].offset), float(t[2].offset)};
  for (std::size_t i = 0; i < n; ++i) {
    float* p = &pixels[i * ch];
    for (int c = 0; c < 3; ++c) p[c] = std::clamp(gain[c] * p[c] + offset[c], 0.0f, 1.0f);
  }
}

void RestoreWithRange(Image& image, const std::vector<float>& range_m,
                      const WaterProperties& water, double light_factor) {
  const int ch = image.Channels();
  std::vector<float>& pixels = image.Pixels();
  const std::size_t n = pixels.size() / ch;
  Ensure(range_m.size() == n, "RestoreWithRange: one range per pixel");
  for (std::size_t i = 0; i < n; ++i) {
    const double d = range_m[i];
    if (!(d > 0)) continue;
    float* p = &pixels[i * ch];
    const Rgb r = ReflectanceFromObserved(water, {p[0], p[1], p[2]}, d, light_factor * d);
    for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(r[c]);
  }
}

void EqualiseLightness(Image& image, double clip_limit, int tiles) {
  const int w = image.Width(), h = image.Height(), ch = image.Channels();
  cv::Mat rgb(h, w, CV_32FC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* p = &image.Pixels()[(static_cast<std::size_t>(y) * w + x) * ch];
      rgb.at<cv::Vec3f>(y, x) = cv::Vec3f(p[0], p[1], p[2]);
    }
  }
  cv::Mat lab;
  cv::cvtColor(rgb, lab, cv::COLOR_RGB2Lab);  // float: L in [0, 100]
  std::vector<cv::Mat> planes;
  cv::split(lab, planes);
  cv::Mat l16;
  planes[0].convertTo(l16, CV_16U, 65535.0 / 100.0);
  // OpenCV scales the clip limit by tile area / histogram bins, and a 16-bit histogram has 256
  // times the bins of an 8-bit one: scale it back so that --clahe-clip means what it does for
  // 8-bit images.
  auto clahe = cv::createCLAHE(clip_limit * 256.0, cv::Size(tiles, tiles));
  clahe->apply(l16, l16);
  l16.convertTo(planes[0], CV_32F, 100.0 / 65535.0);
  cv::merge(planes, lab);
  cv::cvtColor(lab, rgb, cv::COLOR_Lab2RGB);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = &image.Pixels()[(static_cast<std::size_t>(y) * w + x) * ch];
      const cv::Vec3f v = rgb.at<cv::Vec3f>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = std::clamp(v[c], 0.0f, 1.0f);
    }
  }
}

}  // namespace benthic
