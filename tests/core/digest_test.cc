#include "benthic/core/digest.h"

#include <gtest/gtest.h>

#include <string>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;
using testing::WriteTextFile;

TEST(Digest, KnownFnv1a64Values) {
  EXPECT_EQ(Digest().Hex(), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(Digest().Update("").Hex(), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(Digest().Update("a").Hex(), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(Digest().Update("foobar").Hex(), "fnv1a64:85944171f73967e8");
}

TEST(Digest, UpdatesConcatenate) {
  EXPECT_EQ(Digest().Update("foo").Update("bar").Hex(), Digest().Update("foobar").Hex());
  EXPECT_NE(Digest().Update("ab").Hex(), Digest().Update("ba").Hex());
}

TEST(Digest, IntegerIsItsEightLittleEndianBytes) {
  const std::string bytes("\x04\x03\x02\x01\x00\x00\x00\x00", 8);
  EXPECT_EQ(Digest().Update(std::int64_t{0x01020304}).Hex(), Digest().Update(bytes).Hex());
  EXPECT_NE(Digest().Update(std::int64_t{1}).Hex(), Digest().Update(std::int64_t{2}).Hex());
}

TEST(Digest, UpdateFileEqualsUpdateOfItsBytes) {
  ScratchDir dir;
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += static_cast<char>((i * 7919) & 0xff);  // > 64 KiB
  WriteTextFile(dir / "data.bin", bytes);
  EXPECT_EQ(Digest().UpdateFile(dir / "data.bin").Hex(), Digest().Update(bytes).Hex());
  WriteTextFile(dir / "empty", "");
  EXPECT_EQ(Digest().UpdateFile(dir / "empty").Hex(), Digest().Hex());
}

TEST(Digest, MissingFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "absent.bin";
  try {
    Digest().UpdateFile(path);
    FAIL() << "no BadInput";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace benthic
