#include "benthic/image/image_probe.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "benthic/core/database.h"
#include "benthic/core/error.h"
#include "benthic/image/image.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::ReadTextFile;
using testing::ScratchDir;
using testing::WriteTestImage;
using testing::WriteTextFile;


#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

// Writes the first half of `source`'s bytes to `target`.
void WriteFirstHalf(const std::string& source, const std::string& target) {
  const std::string bytes = ReadTextFile(source);
  ASSERT_GT(bytes.size(), 1000u);
  WriteTextFile(target, bytes.substr(0, bytes.size() / 2));
}

TEST(ProbeImage, Png) {
  ScratchDir dir;
  WriteTestImage(dir / "a.png", 37, 21);
  for (const VerifyLevel level : {VerifyLevel::kHeader, VerifyLevel::kFull}) {
    const ImageInfo info = ProbeImage(dir / "a.png", level);
    EXPECT_EQ(info.width, 37);
    EXPECT_EQ(info.height, 21);
    EXPECT_EQ(info.channels, 3);
    EXPECT_EQ(info.format, "png");
    EXPECT_EQ(info.bits_per_sample, 8);
  }
}

TEST(ProbeImage, Jpeg) {
  ScratchDir dir;
  WriteTestImage(dir / "a.jpg", 64, 48);
  const ImageInfo info = ProbeImage(dir / "a.jpg", VerifyLevel::kFull);
  EXPECT_EQ(info.width, 64);
  EXPECT_EQ(info.height, 48);
  EXPECT_EQ(info.channels, 3);
  EXPECT_EQ(info.format, "jpeg");
  EXPECT_EQ(info.bits_per_sample, 8);
}

TEST(ProbeImage, GreyPng) {
  ScratchDir dir;
  ASSERT_TRUE(cv::imwrite(dir / "grey.png", cv::Mat(10, 20, CV_8UC1, cv::Scalar(7))));
  const ImageInfo info = ProbeImage(dir / "grey.png");
  EXPECT_EQ(info.width, 20);
  EXPECT_EQ(info.height, 10);
  EXPECT_EQ(info.channels, 1);
}

TEST(ProbeImage, SixteenBitTiff) {
  ScratchDir dir;
  cv::Mat image(30, 50, CV_16UC3);
  cv::randu(image, 0, 65535);
  ASSERT_TRUE(cv::imwrite(dir / "a.tif", image));
  for (const VerifyLevel level : {VerifyLevel::kHeader, VerifyLevel::kFull}) {
    const ImageInfo info = ProbeImage(dir / "a.tif", level);
    EXPECT_EQ(info.width, 50);
    EXPECT_EQ(info.height, 30);
    EXPECT_EQ(info.channels, 3);
    EXPECT_EQ(info.format, "tiff");
    EXPECT_EQ(info.bits_per_sample, 16);
  }
}

TEST(ProbeImage, TextFileNamedJpgNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "x.jpg";
  WriteTextFile(path, "this is a text file, not a JPEG\n");
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(path); }), path);
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(path, VerifyLevel::kFull); }), path);
}

// A damaged run-length-encoded BMP whose header declares 553 million pixels a row: OpenImageIO
// 2.4's BMP reader threw std::length_error out of ImageInput::open (found by
// fuzz/image_probe_fuzz.cc). BadInput naming the file, from the probe and from the readers.
TEST(ProbeImage, ReaderThatThrowsIsBadInput) {
  ScratchDir dir;
  const std::string path = dir / "rle.bmp";
  const std::string bytes(
      "\x42\x4d\xc6\x00\x00\x00\x00\x00\x00\x00\x36\x00\x00\x00\x28\x00"
      "\x00\x00\x08\x00\x00\x21\x06\x00\x00\x00\x01\x00\x18\x00\x01\x00"
      "\x00\x00\x00\x00\x00\x18\x00\x00\xff\xff\xff\x5d\xff\xff\xff\xff"
      "\x46\x3f\x62\x5b\x54\x77",
      54);
  WriteTextFile(path, bytes);
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(path); }), path + ": not a readable image");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadImage(path); }), path + ": not a readable image");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadGrey8(path); }), path + ": not a readable image");
}

TEST(ProbeImage, MissingFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "absent.png";
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(path); }), path);
}

TEST(ProbeImage, FolderIsBadInput) {
  ScratchDir dir;
  std::filesystem::create_directory(dir / "folder.jpg");
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(dir / "folder.jpg"); }), dir / "folder.jpg");
}

TEST(ProbeImage, TruncatedJpegFailsFullCheck) {
  ScratchDir dir;
  WriteTestImage(dir / "whole.jpg", 256, 256, 3);
  WriteFirstHalf(dir / "whole.jpg", dir / "half.jpg");
  // The header is intact, so the header probe may succeed; decoding every pixel must fail.
  try {
    const ImageInfo info = ProbeImage(dir / "half.jpg", VerifyLevel::kHeader);
    EXPECT_EQ(info.width, 256);
  } catch (const BadInput& e) {
    EXPECT_CONTAINS(e.what(), dir / "half.jpg");
  }
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(dir / "half.jpg", VerifyLevel::kFull); }),
                  dir / "half.jpg");
}

TEST(ProbeImage, TruncatedPngFailsFullCheck) {
  ScratchDir dir;
  WriteTestImage(dir / "whole.png", 256, 256, 4);
  WriteFirstHalf(dir / "whole.png", dir / "half.png");
  try {
    const ImageInfo info = ProbeImage(dir / "half.png", VerifyLevel::kHeader);
    EXPECT_EQ(info.width, 256);
  } catch (const BadInput& e) {
    EXPECT_CONTAINS(e.what(), dir / "half.png");
  }
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(dir / "half.png", VerifyLevel::kFull); }),
                  dir / "half.png");
}

TEST(ProbeImage, TruncatedTiffFailsFullCheck) {
  ScratchDir dir;
  WriteTestImage(dir / "whole.tif", 256, 256, 5);
  WriteFirstHalf(dir / "whole.tif", dir / "half.tif");
  EXPECT_CONTAINS(BadInputMessage([&] { ProbeImage(dir / "half.tif", VerifyLevel::kFull); }),
                  dir / "half.tif");
}

// An image replaced after benthic-init by one of another size is refused by name, before any
// pixel is decoded; an unreadable one is left for the decoder to report.
TEST(CheckImagesFitTheirCameras, RefusesAnImageOfAnotherSize) {
  ScratchDir dir;
  Database db = Database::Create(dir / "database.db");
  db.AddCamera({CameraId(), 4, 64, 48, {50, 50, 32, 24, 0, 0, 0, 0}, false});
  db.AddImage({ImageId(), "a.png", CameraId(1)});
  db.AddImage({ImageId(), "b.png", CameraId(1)});
  db.AddImage({ImageId(), "c.png", CameraId(1)});
  WriteTestImage(dir / "a.png", 64, 48);
  WriteTestImage(dir / "b.png", 80, 48);
  WriteTextFile(dir / "c.png", "not an image");
  const std::map<ImageId, std::string> good = {{ImageId(1), dir / "a.png"},
                                               {ImageId(3), dir / "c.png"}};
  CheckImagesFitTheirCameras(db, good);
  const std::string message = BadInputMessage([&] {
    CheckImagesFitTheirCameras(db, {{ImageId(1), dir / "a.png"}, {ImageId(2), dir / "b.png"}});
  });
  EXPECT_CONTAINS(message, dir / "b.png: the image is 80 x 48 pixels but its camera (b.png in "
                                 "the project) is 64 x 48: the image was replaced after "
                                 "benthic-init");
  // The decoders check the size they are given before decoding.
  const ExpectedSize size = CameraSizes(db).at(ImageId(2));
  EXPECT_CONTAINS(BadInputMessage([&] { ReadGrey8(dir / "b.png", &size); }), "80 x 48");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadImage(dir / "b.png", &size); }), "80 x 48");
  EXPECT_EQ(ReadGrey8(dir / "a.png", &size).width, 64);
}

// A header claiming 100000 x 100000 pixels ended in a bare std::bad_alloc (exit 1): refused,
// naming the file, before anything is allocated.
TEST(CheckDecodable, AHugeDeclaredSizeIsRefusedFromTheHeader) {
  ScratchDir dir;
  const std::string path = dir / "huge.ppm";
  WriteTextFile(path, "P6\n100000 100000\n255\n" + std::string(64, '\x7f'));
  for (const auto& read : std::vector<std::function<void()>>{
           [&] { ProbeImage(path); }, [&] { ReadImage(path); }, [&] { ReadGrey8(path); }}) {
    EXPECT_CONTAINS(BadInputMessage(read), path + ": the header declares 100000 x 100000 pixels");
  }
  CheckDecodable(path, 4000, 3000, 3, 4);  // 144 MB: fine
}

TEST(HasImageExtension, Cases) {
  for (const char* yes : {"a.jpg", "a.JPG", "dir/b.jpeg", "c.Png", "d.tif", "e.TIFF", "f.bmp",
                          "g.pgm", "h.ppm", "i.pnm", "j.exr", "/abs/path/k.JpEg"}) {
    EXPECT_TRUE(HasImageExtension(yes)) << yes;
  }
  for (const char* no : {"a.txt", "b", "c.jpg.txt", "d.yml", ".jpg", "e.gif", "f.jp", "jpg"}) {
    EXPECT_FALSE(HasImageExtension(no)) << no;
  }
}

TEST(ProbeImage, SharedUnderwaterStill) {
  BENTHIC_REQUIRE_SHARED_DATA(dir, "underwater-stills");
  const ImageInfo info = ProbeImage(dir + "/uw_1.jpg", VerifyLevel::kFull);
  EXPECT_EQ(info.width, 256);
  EXPECT_EQ(info.height, 256);
  EXPECT_EQ(info.channels, 3);
  EXPECT_EQ(info.format, "jpeg");
  EXPECT_EQ(info.bits_per_sample, 8);
}

}  // namespace
}  // namespace benthic
