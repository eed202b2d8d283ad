#include "benthic/matching/stereo_limits.h"

#include <gtest/gtest.h>

namespace benthic {
namespace {

TEST(StereoLimits, ScaleWithTheLargerSideAboveTheReference) {
  EXPECT_EQ(StereoSizeFactor(340, 256), 1.0);
  EXPECT_EQ(StereoSizeFactor(1360, 1024), 1.0);
  EXPECT_EQ(StereoSizeFactor(2720, 2048), 2.0);
  EXPECT_EQ(StereoSizeFactor(2048, 2720), 2.0);  // a portrait image: its larger side
  EXPECT_DOUBLE_EQ(StereoSizeFactor(2592, 1944), 2592 / 1360.0);
}

TEST(StereoLimits, DefaultsAreTheReferencesTimesTheFactor) {
  StereoBand band;
  PhotometricCheck check;
  ApplyStereoPixelLimits(StereoPixelLimits{}, 2720, 2048, band, check);
  EXPECT_EQ(band.max_scale_px, 16);
  EXPECT_EQ(band.gradient.radius_px, 160);
  EXPECT_EQ(check.radius_px, 4);
  EXPECT_EQ(check.max_offset_px, 1.0);
  EXPECT_EQ(check.search_px, 4.0);
  // Small images keep the references.
  ApplyStereoPixelLimits(StereoPixelLimits{}, 340, 256, band, check);
  EXPECT_EQ(band.max_scale_px, 8);
  EXPECT_EQ(band.gradient.radius_px, 80);
  EXPECT_EQ(check.radius_px, 2);
  EXPECT_EQ(check.max_offset_px, 0.5);
  EXPECT_EQ(check.search_px, 2.0);
  // 2592 px: x 1.906, the photometric radius rounded to 4.
  ApplyStereoPixelLimits(StereoPixelLimits{}, 2592, 1944, band, check);
  EXPECT_EQ(check.radius_px, 4);
  EXPECT_DOUBLE_EQ(band.max_scale_px, 8 * 2592 / 1360.0);
}

TEST(StereoLimits, GivenLimitsAreKeptAtEverySize) {
  StereoPixelLimits given;
  given.max_scale_px = 400;
  given.gradient_radius_px = 300;
  given.photometric_radius_px = 32;
  given.photometric_max_offset_px = 1.5;
  StereoBand band;
  PhotometricCheck check;
  ApplyStereoPixelLimits(given, 2720, 2048, band, check);
  EXPECT_EQ(band.max_scale_px, 400);
  EXPECT_EQ(band.gradient.radius_px, 300);
  EXPECT_EQ(check.radius_px, 32);
  EXPECT_EQ(check.max_offset_px, 1.5);
  EXPECT_EQ(check.search_px, 4.0);
  ApplyStereoPixelLimits(given, 340, 256, band, check);
  EXPECT_EQ(band.max_scale_px, 400);
  EXPECT_EQ(check.search_px, 3.0);  // twice the offset allowed: a peak beside it is seen
}

}  // namespace
}  // namespace benthic
