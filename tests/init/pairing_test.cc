#include "benthic/init/pairing.h"

#include <gtest/gtest.h>

#include "benthic/core/error.h"

namespace benthic {
namespace {

const std::string kLastNumber = R"((\d+)\D*$)";

TEST(Pairing, PairsByLastNumberInTheName) {
  const Pairing p = PairImages({"/a/left01.jpg", "/a/left02.jpg", "/a/left10.jpg"},
                               {"/a/right10.jpg", "/a/right2.jpg", "/a/right01.jpg"}, kLastNumber);
  ASSERT_EQ(p.pairs.size(), 3u);
  EXPECT_TRUE(p.unpaired.empty());
  // Ordered by the key's numeric value; "02" and "2" are the same key.
  EXPECT_EQ(p.pairs[0].key, "1");
  EXPECT_EQ(p.pairs[0].left, "/a/left01.jpg");
  EXPECT_EQ(p.pairs[0].right, "/a/right01.jpg");
  EXPECT_EQ(p.pairs[1].right, "/a/right2.jpg");
  EXPECT_EQ(p.pairs[2].key, "10");
}

TEST(Pairing, SameNamesInTwoFolders) {
  const Pairing p = PairImages({"/cam0/000123.png", "/cam0/000124.png"},
                               {"/cam1/000124.png", "/cam1/000123.png"}, kLastNumber);
  ASSERT_EQ(p.pairs.size(), 2u);
  EXPECT_EQ(p.pairs[0].left, "/cam0/000123.png");
  EXPECT_EQ(p.pairs[0].right, "/cam1/000123.png");
}

TEST(Pairing, ReportsEveryUnpairedImage) {
  const Pairing p = PairImages({"/l/L1.png", "/l/L2.png", "/l/L3.png", "/l/notes.png"},
                               {"/r/R1.png", "/r/R3.png", "/r/R4.png"}, kLastNumber);
  ASSERT_EQ(p.pairs.size(), 2u);
  EXPECT_EQ(p.unpaired, (std::vector<std::string>{"/l/L2.png", "/l/notes.png", "/r/R4.png"}));
}

TEST(Pairing, CustomRegexCapturesATimestamp) {
  const std::string re = R"(_(\d{8}T\d{6})_)";
  const Pairing p = PairImages({"/s/L_20230101T101010_123.png", "/s/L_20230101T101011_007.png"},
                               {"/s/R_20230101T101011_009.png", "/s/R_20230101T101010_125.png"},
                               re);
  ASSERT_EQ(p.pairs.size(), 2u);
  EXPECT_EQ(p.pairs[0].key, "20230101T101010");
  EXPECT_EQ(p.pairs[0].right, "/s/R_20230101T101010_125.png");
}

TEST(Pairing, DuplicateKeysOnOneSideAreBadInput) {
  try {
    PairImages({"/l/a7.png", "/l/b007.png"}, {"/r/7.png"}, kLastNumber);
    FAIL() << "expected BadInput";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("/l/a7.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/l/b007.png"), std::string::npos) << e.what();
  }
}

TEST(Pairing, RegexWithoutGroupOrInvalidIsBadInput) {
  EXPECT_THROW(PairImages({"/l/1.png"}, {"/r/1.png"}, R"(\d+)"), BadInput);
  EXPECT_THROW(PairImages({"/l/1.png"}, {"/r/1.png"}, "(unclosed"), BadInput);
}

TEST(Pairing, KeyOfOneName) {
  EXPECT_EQ(PairKey("/x/GOPR0042.JPG", kLastNumber), "42");
  EXPECT_EQ(PairKey("/x/img_0000.png", kLastNumber), "0");
  EXPECT_EQ(PairKey("/x/nodigits.png", kLastNumber), "");
}

}  // namespace
}  // namespace benthic
