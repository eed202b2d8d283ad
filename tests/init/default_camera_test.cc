// The default camera of images without a calibration: the EXIF focal length when the tags give
// one, else 1.2 x the larger side; the principal point at the centre; no distortion.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <vector>

#include "benthic/init/default_camera.h"
#include "testing/testing.h"

namespace benthic {
namespace {

ImageInfo Info(int width, int height) {
  ImageInfo info;
  info.width = width;
  info.height = height;
  return info;
}

TEST(DefaultCamera, WithoutExifTakesColmapsGuess) {
  const GuessedCamera guess = GuessCamera(Info(640, 360));
  EXPECT_EQ(guess.source, IntrinsicsSource::kDefault);
  EXPECT_EQ(guess.camera.model, CameraModel::kOpenCv);
  // COLMAP's convention: the centre of a 640 x 360 image is at (320, 180).
  EXPECT_EQ(guess.camera.params, (std::vector<double>{768, 768, 320, 180, 0, 0, 0, 0}));
  EXPECT_EQ(GuessCamera(Info(360, 640)).camera.Fx(), 768);
}

TEST(DefaultCamera, ExifFocalLengthFromTheFocalPlaneResolution) {
  ImageInfo info = Info(1000, 750);
  info.focal_length_mm = 4.0;
  info.focal_plane_px_per_mm = 250;  // 4 um pixels
  EXPECT_DOUBLE_EQ(ExifFocalLengthPx(info), 1000);
  info.exif_width = 4000;  // the resolution is the full sensor's: the image is a quarter of it
  EXPECT_DOUBLE_EQ(ExifFocalLengthPx(info), 250);
  const GuessedCamera guess = GuessCamera(info);
  EXPECT_EQ(guess.source, IntrinsicsSource::kExif);
  EXPECT_EQ(guess.camera.params, (std::vector<double>{250, 250, 500, 375, 0, 0, 0, 0}));
}

TEST(DefaultCamera, ExifFocalLengthFromThe35mmEquivalent) {
  ImageInfo info = Info(3600, 2400);  // a 3:2 frame: its diagonal is 36 x 24 mm's, scaled
  info.focal_length_35mm = 24;
  info.focal_length_mm = 4.0;  // without the focal plane's resolution it says nothing in pixels
  EXPECT_NEAR(ExifFocalLengthPx(info), 2400, 1e-9);
}

TEST(DefaultCamera, ImplausibleExifIsIgnored) {
  ImageInfo info = Info(1000, 750);
  info.focal_length_35mm = 0.5;  // 0.012 x the larger side
  EXPECT_EQ(ExifFocalLengthPx(info), 0);
  EXPECT_EQ(GuessCamera(info).source, IntrinsicsSource::kDefault);
  EXPECT_EQ(GuessCamera(info).camera.Fx(), 1200);
}

TEST(DefaultCamera, ProbeReadsTheExifTags) {
  testing::ScratchDir dir;
  const std::string path = dir / "exif.jpg";
  OIIO::ImageSpec spec(64, 48, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Exif:FocalLength", 4.5f);
  spec.attribute("Exif:FocalLengthIn35mmFilm", 28);
  spec.attribute("Exif:FocalPlaneXResolution", 20.0f);
  spec.attribute("Exif:FocalPlaneResolutionUnit", 3);  // centimetres
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  const std::vector<unsigned char> pixels(64 * 48 * 3, 128);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_TRUE(out->close());
  const ImageInfo info = ProbeImage(path);
  EXPECT_FLOAT_EQ(info.focal_length_mm, 4.5f);
  EXPECT_FLOAT_EQ(info.focal_length_35mm, 28);
  EXPECT_DOUBLE_EQ(info.focal_plane_px_per_mm, 2.0);
  EXPECT_DOUBLE_EQ(ExifFocalLengthPx(info), 9.0);  // 4.5 mm x 2 px/mm
  EXPECT_EQ(IntrinsicsSourceName(GuessCamera(info).source), std::string("exif"));
  EXPECT_EQ(IntrinsicsMetaKey(CameraId(3)), "intrinsics.3");
}

}  // namespace
}  // namespace benthic
