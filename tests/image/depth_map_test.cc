// benthic's depth map file and COLMAP's dense arrays (image/depth_map.h,
// image/colmap_depth_map.h): round trips, known bytes, and the files a reader must refuse.
#include "benthic/image/depth_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "benthic/core/error.h"
#include "benthic/image/colmap_depth_map.h"
#include "benthic/image/image_io.h"
#include "testing/testing.h"

namespace benthic {
namespace {

namespace fs = std::filesystem;

DepthMap Example() {
  DepthMap map;
  map.width = 3;
  map.height = 2;
  map.depth = {1.5f, 2.25f, NAN, 4.0f, 0.125f, 1e-3f};
  map.normals = {0, 0, -1, 0.6f, 0, -0.8f, NAN, NAN, NAN, 0, 1, 0, 1, 0, 0, 0, -0.6f, -0.8f};
  map.confidence = {1, 0.5f, 0, 0.25f, 0.75f, 0.125f};
  map.image_id = ImageId(42);
  map.image_name = "dive 3/left/000017.png";
  map.depth_min = 0.5f;
  map.depth_max = 6.0f;
  return map;
}

// Equal floats, NaN equal to NaN.
void ExpectSameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i])) {
      EXPECT_TRUE(std::isnan(b[i])) << i;
    } else {
      EXPECT_EQ(a[i], b[i]) << i;
    }
  }
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Expects `read(path)` to throw a BadInput whose message names `path` and contains `says`.
void ExpectRefused(const std::function<void(const std::string&)>& read, const std::string& path,
                   const std::string& says) {
  const std::string message = testing::BadInputMessage([&] { read(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find(says), std::string::npos) << message;
}

class DepthMapFile : public ::testing::Test {
 protected:
  testing::ScratchDir scratch_;
  const std::string& dir_ = scratch_.Path();
  std::string Path(const std::string& name) const { return scratch_ / name; }
};

TEST_F(DepthMapFile, RoundTripKeepsEverything) {
  const DepthMap map = Example();
  WriteDepthMap(Path("a.bdm"), map);
  const DepthMap back = ReadDepthMap(Path("a.bdm"));
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  ExpectSameFloats(back.depth, map.depth);
  ExpectSameFloats(back.normals, map.normals);
  ExpectSameFloats(back.confidence, map.confidence);
  EXPECT_EQ(back.image_id, ImageId(42));
  EXPECT_EQ(back.image_name, map.image_name);
  EXPECT_EQ(back.depth_min, 0.5f);
  EXPECT_EQ(back.depth_max, 6.0f);
  // No temporary left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(DepthMapFile, DepthAloneHasTheDocumentedLayout) {
  DepthMap map;
  map.width = 2;
  map.height = 1;
  map.depth = {1.0f, NAN};
  map.image_name = "x";
  WriteDepthMap(Path("b.bdm"), map);
  const std::string bytes = Bytes(Path("b.bdm"));
  ASSERT_EQ(bytes.size(), 52u + 1 + 8);
  EXPECT_EQ(bytes.substr(0, 16), "benthic depthmap");
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v * 256 + static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  EXPECT_EQ(u32(16), 1u);  // version
  EXPECT_EQ(u32(20), 2u);  // width
  EXPECT_EQ(u32(24), 1u);  // height
  EXPECT_EQ(u32(28), 1u);  // depth only
  EXPECT_EQ(bytes.substr(32, 8), std::string(8, '\xff'));  // image id -1
  EXPECT_EQ(u32(48), 1u);
  EXPECT_EQ(bytes[52], 'x');
  EXPECT_EQ(u32(53), 0x3f800000u);  // 1.0f
  const DepthMap back = ReadDepthMap(Path("b.bdm"));
  EXPECT_FALSE(back.image_id.Valid());
  EXPECT_FALSE(back.HasNormals());
  EXPECT_FALSE(back.HasConfidence());
  ExpectSameFloats(back.depth, map.depth);
}

TEST_F(DepthMapFile, RefusesMissingTruncatedForeignAndNewerFiles) {
  const auto read = [](const std::string& p) { ReadDepthMap(p); };
  ExpectRefused(read, Path("missing.bdm"), "cannot open");
  WriteDepthMap(Path("full.bdm"), Example());
  const std::string bytes = Bytes(Path("full.bdm"));
  for (std::size_t keep : {std::size_t{10}, std::size_t{30}, std::size_t{60}, bytes.size() - 1}) {
    Write(Path("short.bdm"), bytes.substr(0, keep));
    ExpectRefused(read, Path("short.bdm"), keep < 16 ? "not a benthic depth map" : "truncated");
  }
  Write(Path("long.bdm"), bytes + "xyz");
  ExpectRefused(read, Path("long.bdm"), "3 bytes after");
  std::string foreign = bytes;
  foreign[0] = 'B';
  Write(Path("foreign.bdm"), foreign);
  ExpectRefused(read, Path("foreign.bdm"), "not a benthic depth map");
  std::string newer = bytes;
  newer[16] = 2;
  Write(Path("newer.bdm"), newer);
  ExpectRefused(read, Path("newer.bdm"), "version 2 is newer than this benthic reads (1)");
  std::string flags = bytes;
  flags[28] = 9;
  Write(Path("flags.bdm"), flags);
  ExpectRefused(read, Path("flags.bdm"), "content flags 9");
}

TEST_F(DepthMapFile, WritingAMapWithWrongSizesIsAnInternalError) {
  DepthMap map = Example();
  map.normals.pop_back();
  EXPECT_THROW(WriteDepthMap(Path("bad.bdm"), map), InternalError);
  EXPECT_FALSE(fs::exists(Path("bad.bdm")));
}

TEST_F(DepthMapFile, ColmapDepthMapOfKnownBytes) {
  // 2 x 2, one channel: "2&2&1&" and the floats 1, 2, 0, -1 (little-endian), row by row.
  std::string bytes = "2&2&1&";
  for (std::uint32_t v : {0x3f800000u, 0x40000000u, 0x00000000u, 0xbf800000u}) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  Write(Path("d.bin"), bytes);
  const DepthMap map = ReadColmapDepthMap(Path("d.bin"));
  EXPECT_EQ(map.width, 2);
  EXPECT_EQ(map.height, 2);
  ExpectSameFloats(map.depth, {1.0f, 2.0f, NAN, NAN});  // COLMAP's depth <= 0: none
  // Written back: NaN becomes 0, the header and the rest as COLMAP writes them.
  WriteColmapDepthMap(Path("d2.bin"), map);
  std::string expected = bytes;
  std::memset(&expected[6 + 12], 0, 4);  // -1 was read as none
  EXPECT_EQ(Bytes(Path("d2.bin")), expected);
}

TEST_F(DepthMapFile, ColmapNormalMapIsChannelPlanes) {
  DepthMap map = Example();
  WriteColmapNormalMap(Path("n.bin"), map);
  const std::string bytes = Bytes(Path("n.bin"));
  ASSERT_EQ(bytes.substr(0, 6), "3&2&3&");
  ASSERT_EQ(bytes.size(), 6 + 4u * 18);
  const auto value = [&](int c, int y, int x) {
    float v;
    std::memcpy(&v, &bytes[6 + 4 * ((c * 2 + y) * 3 + x)], 4);
    return v;
  };
  EXPECT_EQ(value(2, 0, 1), -0.8f);  // pixel (1, 0): (0.6, 0, -0.8)
  EXPECT_EQ(value(0, 0, 1), 0.6f);
  EXPECT_EQ(value(1, 1, 0), 1.0f);   // pixel (0, 1): (0, 1, 0)
  EXPECT_EQ(value(0, 0, 2), 0.0f);   // pixel (2, 0): NaN written as 0
  WriteColmapDepthMap(Path("d.bin"), map);
  DepthMap back = ReadColmapDepthMap(Path("d.bin"));
  ReadColmapNormalMap(Path("n.bin"), back);
  std::vector<float> expected = map.normals;
  for (int i = 6; i < 9; ++i) expected[i] = 0;
  ExpectSameFloats(back.normals, expected);
}

TEST_F(DepthMapFile, ColmapReadersRefuseMalformedFiles) {
  const auto depth = [](const std::string& p) { ReadColmapDepthMap(p); };
  ExpectRefused(depth, Path("none.bin"), "cannot open");
  Write(Path("text.bin"), "hello");
  ExpectRefused(depth, Path("text.bin"), "not a COLMAP depth or normal map");
  Write(Path("zero.bin"), "0&2&1&");
  ExpectRefused(depth, Path("zero.bin"), "not a COLMAP depth or normal map");
  Write(Path("short.bin"), "2&2&1&" + std::string(15, '\0'));
  ExpectRefused(depth, Path("short.bin"), "truncated");
  Write(Path("long.bin"), "1&1&1&" + std::string(6, '\0'));
  ExpectRefused(depth, Path("long.bin"), "2 bytes after");
  Write(Path("three.bin"), "1&1&3&" + std::string(12, '\0'));
  ExpectRefused(depth, Path("three.bin"), "has 1 channel(s), this file has 3");
  DepthMap small;
  small.width = 2;
  small.height = 1;
  small.depth = {1, 1};
  ExpectRefused([&](const std::string& p) { ReadColmapNormalMap(p, small); }, Path("three.bin"),
                "a normal map of 1 x 1 pixels for a depth map of 2 x 1");
}

TEST_F(DepthMapFile, DepthImagesAreOneChannelFloatImages) {
  const float depth[] = {1.5f, NAN, 3.25f, 4.0f, 5.0f, 6.5f};
  WriteImageFloat(Path("d.tif"), depth, 3, 2, 1);
  const DepthMap map = ReadDepthImage(Path("d.tif"));
  EXPECT_EQ(map.width, 3);
  EXPECT_EQ(map.height, 2);
  ExpectSameFloats(map.depth, {depth, depth + 6});
  WriteImageFloat(Path("rgb.tif"), depth, 2, 1, 3);
  ExpectRefused([](const std::string& p) { ReadDepthImage(p); }, Path("rgb.tif"),
                "one channel, this one has 3");
}

}  // namespace
}  // namespace benthic
