// Image writing on a full disk: every format's writer reports the failure, leaves neither a
// truncated file nor a temporary, and keeps the previous file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/image/image.h"
#include "benthic/image/image_io.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using testing::FileNames;
using testing::ScratchDir;

// Noise: it does not compress, so the file is about 3 bytes a pixel.
std::vector<std::uint8_t> Noise(int width, int height) {
  std::vector<std::uint8_t> pixels(3 * static_cast<std::size_t>(width) * height);
  std::uint32_t state = 12345;
  for (auto& p : pixels) {
    state = state * 1664525u + 1013904223u;
    p = static_cast<std::uint8_t>(state >> 24);
  }
  return pixels;
}

// True when `f` throws EnvironmentError naming `path`.
bool ThrowsEnvironmentError(const std::function<void()>& f, const std::string& path) {
  const std::string message = testing::EnvironmentErrorMessage(f);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  return !message.empty();
}

class ImageWriteFullDisk : public ::testing::TestWithParam<const char*> {};

TEST_P(ImageWriteFullDisk, FailsAndKeepsTheOldFile) {
  ScratchDir dir;
  const std::string path = dir / (std::string("out") + GetParam());
  const std::vector<std::uint8_t> small = Noise(8, 8), large = Noise(256, 256);
  WriteImage8(path, small.data(), 8, 8, 3, 100);
  const auto old_size = fs::file_size(path);
  {
    testing::FileSizeLimit limit(20000);  // the large image needs about 196 kB
    EXPECT_TRUE(ThrowsEnvironmentError([&] { WriteImage8(path, large.data(), 256, 256, 3, 100); },
                                       path));
  }
  EXPECT_EQ(fs::file_size(path), old_size);
  EXPECT_EQ(FileNames(dir.Path()), std::set<std::string>{fs::path(path).filename().string()});
  EXPECT_EQ(ReadImage(path).Width(), 8);
}

INSTANTIATE_TEST_SUITE_P(Formats, ImageWriteFullDisk, ::testing::Values(".png", ".jpg", ".tif"));

TEST(ImageWrite, FloatTiffOnAFullDisk) {
  ScratchDir dir;
  const std::string path = dir / "depth.tif";
  std::vector<float> depth(128 * 128);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = std::sin(0.37f * i) * 1000;
  testing::FileSizeLimit limit(4000);
  EXPECT_TRUE(ThrowsEnvironmentError([&] { WriteImageFloat(path, depth.data(), 128, 128, 1); },
                                     path));
  EXPECT_TRUE(fs::is_empty(dir.Path()));
}

TEST(ImageWrite, RealFullFileSystem) {
  ScratchDir dir;
  testing::SmallFilesystem small(dir / "small", 64 * 1024);
  if (!small.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root): skipping";
  const std::vector<std::uint8_t> large = Noise(256, 256);
  for (const char* extension : {".png", ".jpg", ".tif"}) {
    const std::string path = dir / (std::string("small/out") + extension);
    EXPECT_TRUE(ThrowsEnvironmentError([&] { WriteImage8(path, large.data(), 256, 256, 3, 100); },
                                       path))
        << extension;
    EXPECT_TRUE(fs::is_empty(dir / "small")) << extension;
  }
}

}  // namespace
}  // namespace benthic
