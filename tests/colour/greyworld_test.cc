// Greyworld and white balance against exact answers, and images kept as they came: 16 bits
// stay 16 bits, metadata survives.
#include "benthic/colour/greyworld.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "benthic/image/image.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;

// Writes a w x h 16-bit RGB PNG whose channel c alternates between lo[c] and hi[c] (in 1/65535).
std::string WriteTwoLevelImage(const std::string& path, int w, int h, const int lo[3],
                               const int hi[3]) {
  cv::Mat m(h, w, CV_16UC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool high = (x + y) % 2 == 1;
      // OpenCV stores BGR.
      m.at<cv::Vec3w>(y, x) = cv::Vec3w(high ? hi[2] : lo[2], high ? hi[1] : lo[1], high ? hi[0] : lo[0]);
    }
  }
  cv::imwrite(path, m);
  return path;
}

TEST(Greyworld, ExactGainAndOffsetForKnownStatistics) {
  ScratchDir dir;
  // 0.1/0.3, 0.2/0.4, 0.45/0.55: standard deviations 0.1, 0.1, 0.05, all under the target.
  const int lo[3] = {6553, 13107, 29491}, hi[3] = {19660, 26214, 36044};
  Image image = ReadImage(WriteTwoLevelImage(dir / "a.png", 40, 30, lo, hi));
  ChannelStats stats;
  stats.Add(image, {});
  ASSERT_EQ(stats.Count(), 1200);
  // Exact up to the samples' float precision (1/65535 steps held in 32-bit floats).
  constexpr double kFloat = 1e-7;
  for (int c = 0; c < 3; ++c) {
    const double a = lo[c] / 65535.0, b = hi[c] / 65535.0;
    EXPECT_NEAR(stats.Mean(c, {}), (a + b) / 2, kFloat);  // half the pixels at each level
    EXPECT_NEAR(stats.Std(c, {}), (b - a) / 2, kFloat);
  }
  const ColourTransform t = GreyworldTransform(stats, {}, 0.5, 0.2);
  for (int c = 0; c < 3; ++c) {
    const double a = lo[c] / 65535.0, b = hi[c] / 65535.0;
    const double gain = 0.2 / ((b - a) / 2);
    EXPECT_NEAR(t[c].gain, gain, 10 * kFloat * gain);
    EXPECT_NEAR(t[c].offset, 0.5 - gain * (a + b) / 2, 10 * kFloat);
  }
  ApplyTransform(t, image);
  ChannelStats after;
  after.Add(image, {});
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(after.Mean(c, {}), 0.5, 1e-6);
    EXPECT_NEAR(after.Std(c, {}), 0.2, 1e-6);
  }
}

TEST(Greyworld, NeverLowersTheContrast) {
  ScratchDir dir;
  const int lo[3] = {0, 26214, 29491}, hi[3] = {65535, 39321, 36044};  // std 0.5, 0.1, 0.05
  Image image = ReadImage(WriteTwoLevelImage(dir / "wide.png", 10, 10, lo, hi));
  ChannelStats stats;
  stats.Add(image, {});
  const ColourTransform t = GreyworldTransform(stats, {}, 0.5, 0.2);
  const auto half_range = [&](int c) { return (hi[c] - lo[c]) / 2.0 / 65535.0; };  // the std
  EXPECT_NEAR(t[0].gain, 1.0, 1e-6);  // the widest channel keeps its spread
  EXPECT_NEAR(t[1].gain, half_range(0) / half_range(1), 1e-5);  // the others are brought to it
  EXPECT_NEAR(t[2].gain, half_range(0) / half_range(2), 1e-5);
}

TEST(Greyworld, ConstantChannelGivesNoNaN) {
  ScratchDir dir;
  const int lo[3] = {30000, 1000, 0}, hi[3] = {30000, 60000, 0};  // red and blue constant
  Image image = ReadImage(WriteTwoLevelImage(dir / "c.png", 8, 8, lo, hi));
  ChannelStats stats;
  stats.Add(image, {});
  const ColourTransform t = GreyworldTransform(stats, {}, 0.5, 0.2);
  EXPECT_EQ(t[0].gain, 1.0);
  EXPECT_NEAR(t[0].offset, 0.5 - 30000 / 65535.0, 1e-7);
  EXPECT_EQ(t[2].gain, 1.0);
  ApplyTransform(t, image);
  for (float v : image.Pixels()) ASSERT_TRUE(std::isfinite(v));
  EXPECT_NEAR(image.Pixels()[0], 0.5, 1e-6);
  EXPECT_NEAR(image.Pixels()[2], 0.5, 1e-6);
  const ColourTransform wb = WhiteBalanceTransform(stats, {});
  for (const auto& ch : wb) EXPECT_TRUE(std::isfinite(ch.gain));
}

TEST(WhiteBalance, EqualisesTheChannelMeans) {
  ScratchDir dir;
  const int lo[3] = {3000, 20000, 25000}, hi[3] = {9000, 30000, 40000};
  Image image = ReadImage(WriteTwoLevelImage(dir / "w.png", 10, 10, lo, hi));
  ChannelStats stats;
  stats.Add(image, {});
  ApplyTransform(WhiteBalanceTransform(stats, {}), image);
  ChannelStats after;
  after.Add(image, {});
  const double grey = (6000 + 25000 + 32500) / 3.0 / 65535.0;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(after.Mean(c, {}), grey, 1e-6);
}

TEST(Greyworld, RobustStatisticsIgnoreSaturationBorderAndTails) {
  ScratchDir dir;
  cv::Mat m(100, 100, CV_8UC3, cv::Scalar(100, 100, 100));
  m(cv::Rect(40, 40, 10, 10)) = cv::Scalar(255, 255, 255);  // a saturated highlight
  m.row(0) = cv::Scalar(0, 0, 0);                           // a dark border row
  cv::imwrite(dir / "r.png", m);
  const Image image = ReadImage(dir / "r.png");
  ChannelStats stats;
  StatsOptions robust;
  robust.robust = true;
  robust.trim = 0.0;
  robust.border = 0.02;
  stats.Add(image, robust);
  EXPECT_EQ(stats.Count(), 96 * 96 - 100);
  EXPECT_NEAR(stats.Mean(1, robust), 100 / 255.0, 1.0 / 4095);  // histogram resolution
  EXPECT_NEAR(stats.Std(1, robust), 0.0, 1e-3);
  ChannelStats plain;
  plain.Add(image, {});
  EXPECT_GT(plain.Std(1, {}), 0.05);  // the plain statistics see the highlight and the border
}

TEST(Greyworld, PerSurveyStatisticsMergeImages) {
  ScratchDir dir;
  const int lo[3] = {0, 0, 0}, hi[3] = {65535, 65535, 65535};
  const int mid[3] = {32768, 32768, 32768};
  ChannelStats a, b, merged;
  a.Add(ReadImage(WriteTwoLevelImage(dir / "a.png", 10, 10, lo, hi)), {});
  b.Add(ReadImage(WriteTwoLevelImage(dir / "b.png", 10, 10, mid, mid)), {});
  merged.Merge(a);
  merged.Merge(b);
  EXPECT_EQ(merged.Count(), 200);
  EXPECT_NEAR(merged.Mean(0, {}), (0.5 * 100 + 32768 / 65535.0 * 100) / 200, 1e-7);
}

TEST(ImageIo, SixteenBitsStaySixteenBitsWithoutEightBitRounding) {
  ScratchDir dir;
  const int lo[3] = {1001, 2003, 3005}, hi[3] = {40007, 50009, 60011};  // not multiples of 257
  Image image = ReadImage(WriteTwoLevelImage(dir / "in.png", 6, 4, lo, hi));
  EXPECT_EQ(image.BitsPerSample(), 16);
  ColourTransform t;
  for (auto& ch : t) ch = {0.5, 0.1};
  ApplyTransform(t, image);
  WriteImage(dir / "out.png", image);
  const cv::Mat out = cv::imread(dir / "out.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(out.type(), CV_16UC3);
  for (int c = 0; c < 3; ++c) {
    const int expected = static_cast<int>(std::lround((0.5 * lo[c] / 65535.0 + 0.1) * 65535));
    EXPECT_NEAR(out.at<cv::Vec3w>(0, 0)[2 - c], expected, 1) << c;
    EXPECT_NE(expected % 257, 0);  // an 8-bit round trip could not give this value
  }
}

TEST(ImageIo, MetadataSurvives) {
  ScratchDir dir;
  const std::string in = dir / "exif.jpg";
  {
    auto out = OIIO::ImageOutput::create(in);
    OIIO::ImageSpec spec(16, 8, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("Make", "BenthicCam");
    spec.attribute("ExposureTime", 0.004f);  // an EXIF tag
    std::vector<unsigned char> pixels(16 * 8 * 3, 90);
    ASSERT_TRUE(out->open(in, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    out->close();
  }
  Image image = ReadImage(in);
  WriteImage(dir / "copy.jpg", image);
  const Image copy = ReadImage(dir / "copy.jpg");
  EXPECT_EQ(copy.Metadata("Make"), "BenthicCam");
  EXPECT_EQ(copy.BitsPerSample(), 8);
  auto reread = OIIO::ImageInput::open(dir / "copy.jpg");
  EXPECT_NEAR(reread->spec().get_float_attribute("ExposureTime"), 0.004f, 1e-6);
}

}  // namespace
}  // namespace benthic

namespace benthic {
namespace {

TEST(RestoreWithRange, InvertsTheWaterModelPixelByPixel) {
  ScratchDir dir;
  const int lo[3] = {6553, 13107, 29491}, hi[3] = {19660, 26214, 36044};
  Image image = ReadImage(WriteTwoLevelImage(dir / "r.png", 8, 6, lo, hi));
  const std::vector<float> original = image.Pixels();
  const WaterProperties water = WaterPreset("coastal");
  std::vector<float> range(48);
  for (std::size_t i = 0; i < range.size(); ++i) range[i] = 0.5f + 0.1f * i;
  range[5] = std::nanf("");  // no range: left alone
  // The forward model with lights beside the camera: light and view paths both d long.
  for (std::size_t i = 0; i < range.size(); ++i) {
    if (!(range[i] > 0)) continue;
    float* p = &image.Pixels()[3 * i];
    const Rgb t = Transmission(water, range[i]);
    const Rgb seen = ObservedFromSurface(water, {p[0] * t[0], p[1] * t[1], p[2] * t[2]}, range[i]);
    for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(seen[c]);
  }
  RestoreWithRange(image, range, water, 1.0);
  for (std::size_t i = 0; i < original.size(); ++i) {
    ASSERT_NEAR(image.Pixels()[i], original[i], 1e-5) << i;
  }
}

}  // namespace
}  // namespace benthic

namespace benthic {
namespace {

TEST(Clahe, RaisesLocalContrastOfLightnessAndKeepsChroma) {
  ScratchDir dir;
  // A flat, low-contrast image: a faint gradient with a faint pattern, bluish.
  cv::Mat m(64, 64, CV_8UC3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const int v = 100 + x / 8 + ((x / 4 + y / 4) % 2) * 3;
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(v + 30, v + 10, v - 20);  // BGR
    }
  }
  cv::imwrite(dir / "flat.png", m);
  Image image = ReadImage(dir / "flat.png");
  ChannelStats before;
  before.Add(image, {});
  EqualiseLightness(image, 4.0, 4);
  ChannelStats after;
  after.Add(image, {});
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(after.Std(c, {}), 2.0 * before.Std(c, {})) << c;  // more contrast
  }
  // Still bluish: the order of the channel means is kept.
  EXPECT_GT(after.Mean(2, {}), after.Mean(1, {}));
  EXPECT_GT(after.Mean(1, {}), after.Mean(0, {}));
  for (float v : image.Pixels()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

}  // namespace
}  // namespace benthic
