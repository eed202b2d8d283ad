#include "benthic/features/sift.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace benthic {
namespace {

// Grey noise blobs at many scales: plenty of SIFT features (fewer, weaker ones at a lower
// contrast).
GreyImage8 Textured(int width, int height, unsigned seed, double contrast = 1) {
  GreyImage8 image{width, height, std::vector<unsigned char>(std::size_t(width) * height, 128)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> v(image.pixels.size(), 0.5);
  for (int blob = 0; blob < 300; ++blob) {
    const double cx = u(rng) * width, cy = u(rng) * height, r = 2 + 10 * u(rng);
    const double amplitude = contrast * (u(rng) - 0.5);
    for (int y = std::max(0, int(cy - 3 * r)); y < std::min(height, int(cy + 3 * r)); ++y) {
      for (int x = std::max(0, int(cx - 3 * r)); x < std::min(width, int(cx + 3 * r)); ++x) {
        v[std::size_t(y) * width + x] +=
            amplitude * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * r * r));
      }
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    image.pixels[i] = static_cast<unsigned char>(std::clamp(v[i], 0.0, 1.0) * 255 + 0.5);
  }
  return image;
}

double DescriptorNorm(const Descriptors& d, int row) {
  double sum = 0;
  for (int i = 0; i < 128; ++i) sum += double(d.data[row * 128 + i]) * d.data[row * 128 + i];
  return std::sqrt(sum);
}

TEST(Sift, FindsFeaturesInColmapLayout) {
  const FeatureSet f = ExtractSift(Textured(320, 240, 1), SiftOptions{});
  ASSERT_GT(f.keypoints.rows, 100);
  EXPECT_EQ(f.keypoints.cols, 6);
  EXPECT_EQ(f.descriptors.rows, f.keypoints.rows);
  EXPECT_EQ(f.descriptors.cols, 128);
  for (int i = 0; i < f.keypoints.rows; ++i) {
    const float* k = &f.keypoints.data[i * 6];
    EXPECT_GE(k[0], 0);
    EXPECT_LE(k[0], 320);
    // The affine shape is a scaled rotation.
    EXPECT_NEAR(k[2], k[5], 1e-4);
    EXPECT_NEAR(k[3], -k[4], 1e-4);
    EXPECT_GT(std::hypot(k[2], k[4]), 0.5);
    // RootSIFT bytes are 512 x a unit vector, less what rounding and the 255 cap take.
    EXPECT_NEAR(DescriptorNorm(f.descriptors, i), 512, 12);
  }
}

TEST(Sift, KeypointOfABlobSitsAtItsCentreInColmapPixels) {
  // One dark disc on white, centred on OpenCV pixel (40, 30): COLMAP's (40.5, 30.5).
  GreyImage8 image{81, 61, std::vector<unsigned char>(81 * 61, 255)};
  for (int y = 0; y < 61; ++y) {
    for (int x = 0; x < 81; ++x) {
      const double r2 = (x - 40.0) * (x - 40.0) + (y - 30.0) * (y - 30.0);
      image.pixels[y * 81 + x] = static_cast<unsigned char>(255 - 200 * std::exp(-r2 / 18.0) + 0.5);
    }
  }
  const FeatureSet f = ExtractSift(image, SiftOptions{});
  ASSERT_GE(f.keypoints.rows, 1);
  EXPECT_NEAR(f.keypoints.data[0], 40.5, 0.05);
  EXPECT_NEAR(f.keypoints.data[1], 30.5, 0.05);
}

TEST(Sift, PlainSiftDescriptorsAreUnitLengthToo) {
  SiftOptions o;
  o.root_sift = false;
  const FeatureSet f = ExtractSift(Textured(200, 160, 2), o);
  ASSERT_GT(f.descriptors.rows, 10);
  for (int i = 0; i < f.descriptors.rows; ++i) EXPECT_NEAR(DescriptorNorm(f.descriptors, i), 512, 4);
}

TEST(Sift, BlankImageHasNoFeatures) {
  const GreyImage8 blank{64, 48, std::vector<unsigned char>(64 * 48, 90)};
  const FeatureSet f = ExtractSift(blank, SiftOptions{});
  EXPECT_EQ(f.keypoints.rows, 0);
  EXPECT_EQ(f.descriptors.rows, 0);
  EXPECT_TRUE(f.keypoints.data.empty());
}

TEST(Sift, MaxFeaturesKeepsTheStrongest) {
  const GreyImage8 image = Textured(320, 240, 3);
  SiftOptions all;
  all.max_features = 0;
  const FeatureSet every = ExtractSift(image, all);
  ASSERT_GT(every.keypoints.rows, 100);
  SiftOptions o;
  o.max_features = 50;
  const FeatureSet f = ExtractSift(image, o);
  ASSERT_EQ(f.keypoints.rows, 50);
  // The 50 strongest are the first 50 of all (stored strongest first; orientations of one
  // location tie in strength, so their order may differ).
  const auto rows = [](const std::vector<float>& data, int n) {
    std::vector<std::vector<float>> out;
    for (int i = 0; i < n; ++i) out.emplace_back(data.begin() + 6 * i, data.begin() + 6 * i + 6);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(rows(f.keypoints.data, 50), rows(every.keypoints.data, 50));
}

TEST(Sift, UprightFeaturesHaveNoRotation) {
  SiftOptions o;
  o.upright = true;
  const FeatureSet f = ExtractSift(Textured(320, 240, 4), o);
  ASSERT_GT(f.keypoints.rows, 50);
  for (int i = 0; i < f.keypoints.rows; ++i) {
    EXPECT_EQ(f.keypoints.data[i * 6 + 3], 0.0f);  // -scale sin(0)
    EXPECT_EQ(f.keypoints.data[i * 6 + 4], 0.0f);
  }
}

TEST(Sift, SameImageSameFeatures) {
  const GreyImage8 image = Textured(320, 240, 5);
  const FeatureSet a = ExtractSift(image, SiftOptions{});
  const FeatureSet b = ExtractSift(image, SiftOptions{});
  EXPECT_EQ(a.keypoints.data, b.keypoints.data);
  EXPECT_EQ(a.descriptors.data, b.descriptors.data);
}

// The case in small: a small, low-contrast image gives few features at OpenCV's 0.04
// (a median of 187 in the low-cost rig's 676 x 381 tank images); the default threshold adapts
// until the target is found.
TEST(Sift, AdaptiveThresholdFindsTheTargetInAFaintSmallImage) {
  const GreyImage8 image = Textured(320, 240, 6, 0.3);
  SiftOptions fixed;
  fixed.contrast_threshold = 0.04;
  const FeatureSet strict = ExtractSift(image, fixed);
  SiftOptions adaptive;
  adaptive.target_features = 90;  // measured: 45 at 0.04, 84 at 0.02, 99 at 0.0141
  ASSERT_LT(strict.keypoints.rows, adaptive.target_features);
  const FeatureSet f = ExtractSift(image, adaptive);
  EXPECT_GE(f.keypoints.rows, adaptive.target_features);
  EXPECT_LT(f.contrast_threshold, 0.04);
  // Exactly the features of that threshold held fixed: the first step that reaches the target.
  const std::vector<double> steps = AdaptiveContrastThresholds(adaptive.min_contrast_threshold);
  const auto at = std::find(steps.begin(), steps.end(), f.contrast_threshold);
  ASSERT_NE(at, steps.end());
  ASSERT_NE(at, steps.begin());
  fixed.contrast_threshold = *at;
  const FeatureSet same = ExtractSift(image, fixed);
  EXPECT_EQ(same.keypoints.data, f.keypoints.data);
  EXPECT_EQ(same.descriptors.data, f.descriptors.data);
  fixed.contrast_threshold = *(at - 1);
  EXPECT_LT(ExtractSift(image, fixed).keypoints.rows, adaptive.target_features);
}

TEST(Sift, AdaptiveThresholdKeepsOpenCvsDefaultWhereItFindsTheTarget) {
  const GreyImage8 image = Textured(320, 240, 7);
  SiftOptions fixed;
  fixed.contrast_threshold = 0.04;
  const FeatureSet strict = ExtractSift(image, fixed);
  SiftOptions adaptive;
  adaptive.target_features = strict.keypoints.rows;
  const FeatureSet f = ExtractSift(image, adaptive);
  EXPECT_EQ(f.contrast_threshold, 0.04);
  EXPECT_EQ(f.keypoints.data, strict.keypoints.data);
  // The target never exceeds the cap: 50 of them at 0.04, not a lower threshold's 50.
  adaptive.target_features = 100000;
  adaptive.max_features = 50;
  EXPECT_EQ(ExtractSift(image, adaptive).contrast_threshold, 0.04);
  // A blank image tries every step and ends at the lowest, with nothing.
  const GreyImage8 blank{64, 48, std::vector<unsigned char>(64 * 48, 90)};
  const FeatureSet none = ExtractSift(blank, SiftOptions{});
  EXPECT_EQ(none.keypoints.rows, 0);
  EXPECT_EQ(none.contrast_threshold, SiftOptions{}.min_contrast_threshold);
}

TEST(Sift, AdaptiveThresholdsStepBySqrtTwo) {
  const std::vector<double> steps = AdaptiveContrastThresholds(0.005);
  ASSERT_EQ(steps.size(), 7u);
  EXPECT_EQ(steps.front(), 0.04);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_NEAR(steps[i - 1] / steps[i], std::sqrt(2.0), 1e-9);
  EXPECT_EQ(steps.back(), 0.005);
  EXPECT_EQ(AdaptiveContrastThresholds(0.03), (std::vector<double>{0.04, 0.03}));
  EXPECT_EQ(AdaptiveContrastThresholds(0.04), (std::vector<double>{0.04}));
}

}  // namespace
}  // namespace benthic

namespace benthic {
namespace {

TEST(SiftOptions, AdaptiveThresholdsRanges) {
  SiftOptions options;
  OptionRegistry registry;
  options.Register(registry);
  options.contrast_threshold = -0.01;
  EXPECT_EQ(ValueProblem(*registry.Find("contrast-threshold")), "must be at least 0, got -0.01");
  options.min_contrast_threshold = 0.05;
  EXPECT_EQ(ValueProblem(*registry.Find("min-contrast-threshold")), "must be in (0, 0.04], got 0.05");
  options.target_features = 0;
  EXPECT_EQ(ValueProblem(*registry.Find("target-features")), "must be at least 1, got 0");
}

// --sigma 1e308 reached OpenCV, whose Gaussian kernel assertion ended the run with exit 1: the
// option's range now stops it (exit 2, naming it), up to the largest blur OpenCV takes.
TEST(SiftOptions, SigmaBeyondOpenCvsKernelIsRefused) {
  SiftOptions options;
  OptionRegistry registry;
  options.Register(registry);
  options.sigma = 1e308;
  EXPECT_EQ(ValueProblem(*registry.Find("sigma")), "must be in (0, 20], got 1e+308");
  options.sigma = 20;
  EXPECT_EQ(ValueProblem(*registry.Find("sigma")), "");
  GreyImage8 flat{64, 64, std::vector<unsigned char>(64 * 64, 100)};
  EXPECT_EQ(ExtractSift(flat, options).keypoints.rows, 0);  // the largest allowed runs
}

}  // namespace
}  // namespace benthic
