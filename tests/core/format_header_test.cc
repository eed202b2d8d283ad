// The magic + version first line: the version is returned; another magic, a malformed version
// and a newer one are refused naming the file.
#include "benthic/core/format_header.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "benthic/core/error.h"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr FileFormat kFormat{"benthic-thing", 3, "benthic thing file", "thing file"};

std::string MessageOf(std::string_view line) {
  try {
    CheckFormatLine(line, kFormat, "/p/thing.txt");
  } catch (const BadInput& e) {
    return e.what();
  }
  return "";
}

TEST(FormatHeader, WritesAndReadsEveryVersionUpToTheNewest) {
  EXPECT_EQ(FormatLine(kFormat), "benthic-thing 3");
  EXPECT_EQ(CheckFormatLine("benthic-thing 3", kFormat, "p"), 3);
  EXPECT_EQ(CheckFormatLine("benthic-thing 1\r", kFormat, "p"), 1);
}

TEST(FormatHeader, RefusesAnotherMagicAMalformedVersionAndANewerOne) {
  EXPECT_THAT(MessageOf("ply"), AllOf(HasSubstr("/p/thing.txt"), HasSubstr("not a benthic thing file")));
  EXPECT_THAT(MessageOf("benthic-thingy 1"), HasSubstr("not a benthic thing file"));
  EXPECT_THAT(MessageOf("benthic-thing x"), HasSubstr("/p/thing.txt line 1: expected 'benthic-thing 3'"));
  EXPECT_THAT(MessageOf("benthic-thing 0"), HasSubstr("expected"));
  EXPECT_THAT(MessageOf("benthic-thing 2 extra"), HasSubstr("expected"));
  EXPECT_THAT(MessageOf("benthic-thing 4"),
              AllOf(HasSubstr("/p/thing.txt"), HasSubstr("newer benthic (thing file version 4;"),
                    HasSubstr("reads version 3 and older")));
}

}  // namespace
}  // namespace benthic
