// The PLY codec: every format and type round trips exactly, unknown elements and properties are
// kept, and bad files are refused naming the file.
#include "benthic/geometry/ply.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <cstring>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::BadInputMessage;
using testing::ScratchDir;
using testing::WriteTextFile;

// One element of every scalar type at its extremes and a list of doubles.
PlyData EveryType(PlyFormat format) {
  PlyData ply;
  ply.format = format;
  ply.comments = {"made by a test", "second line"};
  PlyElement& e = ply.elements.emplace_back();
  e.name = "sample";
  e.count = 2;
  e.AddScalar("a", PlyType::kInt8, {-128, 127});
  e.AddScalar("b", PlyType::kUint8, {0, 255});
  e.AddScalar("c", PlyType::kInt16, {-32768, 32767});
  e.AddScalar("d", PlyType::kUint16, {0, 65535});
  e.AddScalar("e", PlyType::kInt32, {-2147483648.0, 2147483647});
  e.AddScalar("f", PlyType::kUint32, {0, 4294967295.0});
  e.AddScalar("g", PlyType::kFloat32, {0.1f, -3.5e30f});
  e.AddScalar("h", PlyType::kFloat64, {0.1, -1e300});
  e.AddList("l", PlyType::kUint8, PlyType::kFloat64, {0, 3}, {1.25, -2, 1e-300});
  return ply;
}

class PlyFormats : public ::testing::TestWithParam<PlyFormat> {};

TEST_P(PlyFormats, EveryTypeRoundTripsExactly) {
  ScratchDir dir;
  const PlyData written = EveryType(GetParam());
  WritePly(dir / "t.ply", written);
  const PlyData read = ReadPly(dir / "t.ply");
  EXPECT_EQ(read.format, GetParam());
  EXPECT_EQ(read.comments, written.comments);
  ASSERT_EQ(read.elements.size(), 1u);
  const PlyElement& e = read.elements[0];
  ASSERT_EQ(e.properties.size(), written.elements[0].properties.size());
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const PlyProperty& want = written.elements[0].properties[k];
    EXPECT_EQ(e.properties[k].name, want.name);
    EXPECT_EQ(e.properties[k].type, want.type);
    EXPECT_EQ(e.properties[k].values, want.values) << want.name;
  }
  EXPECT_THAT(e.Find("l")->list_sizes, ElementsAre(0u, 3u));
  EXPECT_EQ(e.Find("l")->list_count, PlyType::kUint8);
  EXPECT_EQ(e.Find("missing"), nullptr);
}

TEST_P(PlyFormats, TheHeaderAloneHasTheCountsAndNoValues) {
  ScratchDir dir;
  PlyData written = EveryType(GetParam());
  PlyElement& face = written.elements.emplace_back();
  face.name = "face";
  face.count = 3;
  face.AddList("vertex_indices", PlyType::kUint8, PlyType::kInt32, {3, 3, 3},
               {0, 1, 2, 0, 1, 2, 0, 1, 2});
  WritePly(dir / "t.ply", written);
  const PlyData header = ReadPlyHeader(dir / "t.ply");
  EXPECT_EQ(header.format, GetParam());
  EXPECT_EQ(header.comments, written.comments);
  ASSERT_EQ(header.elements.size(), 2u);
  EXPECT_EQ(header.elements[0].count, 2u);
  EXPECT_EQ(header.Find("face")->count, 3u);
  EXPECT_TRUE(header.Find("face")->Find("vertex_indices")->IsList());
  EXPECT_TRUE(header.elements[0].Find("h")->values.empty());
  WriteTextFile(dir / "bad.ply", "ply\nformat ascii 1.0\nelement vertex\n");
  EXPECT_THAT(BadInputMessage([&] { ReadPlyHeader(dir / "bad.ply"); }),
              AllOf(HasSubstr("bad.ply"), HasSubstr("end_header")));
}

INSTANTIATE_TEST_SUITE_P(Ply, PlyFormats,
                         ::testing::Values(PlyFormat::kAscii, PlyFormat::kBinaryLittleEndian,
                                           PlyFormat::kBinaryBigEndian));

TEST(Ply, BigEndianBytesAreWhatTheHeaderSays) {
  ScratchDir dir;
  PlyData ply;
  ply.format = PlyFormat::kBinaryBigEndian;
  PlyElement& e = ply.elements.emplace_back();
  e.name = "vertex";
  e.count = 1;
  e.AddScalar("x", PlyType::kFloat32, {1.0});
  e.AddScalar("i", PlyType::kUint16, {258});
  WritePly(dir / "b.ply", ply);
  const std::string text = testing::ReadTextFile(dir / "b.ply");
  const std::string body = text.substr(text.find("end_header\n") + 11);
  EXPECT_EQ(body, std::string("\x3f\x80\x00\x00\x01\x02", 6));
  EXPECT_THAT(text, HasSubstr("format binary_big_endian 1.0\nelement vertex 1\nproperty float x\n"
                              "property ushort i\nend_header\n"));
}

TEST(Ply, ReadsSizedTypeNamesAndCrLfHeaders) {
  ScratchDir dir;
  WriteTextFile(dir / "s.ply", "ply\r\nformat ascii 1.0\r\ncomment hello\r\nelement vertex 2\r\n"
                               "property float32 x\r\nproperty uint8 k\r\nend_header\r\n"
                               "1.5 3\r\n-2 250\r\n");
  const PlyData ply = ReadPly(dir / "s.ply");
  EXPECT_THAT(ply.comments, ElementsAre("hello"));
  EXPECT_THAT(ply.Find("vertex")->Find("x")->values, ElementsAre(1.5, -2));
  EXPECT_THAT(ply.Find("vertex")->Find("k")->values, ElementsAre(3, 250));
}

TEST(Ply, IntegerTypesRoundAndSaturateOnWriting) {
  ScratchDir dir;
  PlyData ply;
  PlyElement& e = ply.elements.emplace_back();
  e.name = "v";
  e.count = 3;
  e.AddScalar("u", PlyType::kUint8, {2.5, -7, 300});
  WritePly(dir / "r.ply", ply);
  EXPECT_THAT(ReadPly(dir / "r.ply").Find("v")->Find("u")->values, ElementsAre(2, 0, 255));
}

TEST(Ply, ColumnsThatDoNotMatchTheCountAreABug) {
  PlyElement e;
  e.name = "v";
  e.count = 2;
  EXPECT_THROW(e.AddScalar("x", PlyType::kFloat32, {1}), InternalError);
  EXPECT_THROW(e.AddList("l", PlyType::kUint8, PlyType::kInt32, {1}, {1}), InternalError);
}

TEST(Ply, WhatTheFileCannotSayIsABug) {
  ScratchDir dir;
  PlyData long_list;
  PlyElement& e = long_list.elements.emplace_back();
  e.name = "face";
  e.count = 1;
  e.AddList("vertex_indices", PlyType::kUint8, PlyType::kInt32, {300}, std::vector<double>(300, 1));
  EXPECT_THROW(WritePly(dir / "l.ply", long_list), InternalError);
  PlyData nan;
  PlyElement& v = nan.elements.emplace_back();
  v.name = "vertex";
  v.count = 1;
  v.AddScalar("red", PlyType::kUint8, {std::nan("")});
  EXPECT_THROW(WritePly(dir / "n.ply", nan), InternalError);
  EXPECT_FALSE(std::filesystem::exists(dir / "l.ply") || std::filesystem::exists(dir / "n.ply"));
}

TEST(Ply, AHugeCountInTheHeaderIsATruncatedFile) {
  ScratchDir dir;
  WriteTextFile(dir / "h.ply", "ply\nformat binary_little_endian 1.0\nelement junk 4000000000000\n"
                               "property double a\nend_header\n" + std::string(16, '\0'));
  EXPECT_THAT(BadInputMessage([&] { ReadPly(dir / "h.ply"); }),
              AllOf(HasSubstr("h.ply"), HasSubstr("declares 4000000000000 of element 'junk'"),
                    HasSubstr("only 16 bytes follow")));
}

// A count is checked against the bytes that follow before anything is allocated for it: 4e9
// vertices of 20 properties over 1 MB of ascii once asked for 160 MB per property.
TEST(Ply, ACountTheFileCannotHoldIsRefusedBeforeAllocating) {
  ScratchDir dir;
  std::string header = "ply\nformat ascii 1.0\nelement vertex 4000000000\n";
  for (int i = 0; i < 20; ++i) header += "property double p" + std::to_string(i) + "\n";
  WriteTextFile(dir / "a.ply", header + "end_header\n" + std::string(1 << 20, '7'));
  EXPECT_THAT(BadInputMessage([&] { ReadPly(dir / "a.ply"); }),
              AllOf(HasSubstr("a.ply"), HasSubstr("declares 4000000000 of element 'vertex'")));
}

// What the header says is all the file may hold: more rows than declared, a count that is not a
// number, a format version other than 1.0.
TEST(Ply, TheHeaderMustDescribeTheFileExactly) {
  ScratchDir dir;
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n";
  const std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 1\n"
                             "property float x\nend_header\n";
  const std::pair<std::string, std::string> cases[] = {
      {ascii + "1\n2\n3\n", "holds more data"},
      {binary + std::string(12, '\0'), "holds more data (8 bytes)"},
      {"ply\nformat ascii 1.0\nelement vertex many\nproperty float x\nend_header\n", "bad PLY element line"},
      {"ply\nformat ascii 1.0\nelement vertex 2x\nproperty float x\nend_header\n1 2\n", "bad PLY element line"},
      {"ply\nformat ascii 9.0\nelement vertex 1\nproperty float x\nend_header\n1\n", "version '9.0'"},
      {"ply\nformat ascii\nelement vertex 1\nproperty float x\nend_header\n1\n", "version ''"},
  };
  int n = 0;
  for (const auto& [text, message] : cases) {
    const std::string path = dir / ("h" + std::to_string(n++) + ".ply");
    WriteTextFile(path, text);
    EXPECT_THAT(BadInputMessage([&] { ReadPly(path); }), AllOf(HasSubstr(path), HasSubstr(message)));
  }
  WriteTextFile(dir / "ok.ply", ascii + "1.5\n\n  \n");  // trailing blank lines are fine
  EXPECT_THAT(ReadPly(dir / "ok.ply").Find("vertex")->Find("x")->values, ElementsAre(1.5));
}

// An element without properties holds nothing whatever its count (found by fuzz/ply_fuzz.cc:
// a header claiming 1e12 such rows kept the reader looping for minutes); obj_info lines are
// part of the format.
TEST(Ply, AnElementWithoutPropertiesIsReadAtOnce) {
  ScratchDir dir;
  WriteTextFile(dir / "empty.ply", "ply\nformat binary_little_endian 1.0\nobj_info scanner 2\n"
                                   "element marker 999999999992\nelement vertex 1\n"
                                   "property uchar x\nend_header\n" + std::string(1, '\x07'));
  const PlyData ply = ReadPly(dir / "empty.ply");
  EXPECT_EQ(ply.Find("marker")->count, 999999999992u);
  EXPECT_THAT(ply.Find("vertex")->Find("x")->values, ElementsAre(7));
  // Written back (in both encodings) at once too, and read back the same.
  for (const PlyFormat format : {PlyFormat::kAscii, PlyFormat::kBinaryLittleEndian}) {
    PlyData copy = ply;
    copy.format = format;
    WritePly(dir / "copy.ply", copy);
    const PlyData back = ReadPly(dir / "copy.ply");
    EXPECT_EQ(back.Find("marker")->count, 999999999992u);
    EXPECT_THAT(back.Find("vertex")->Find("x")->values, ElementsAre(7));
  }
}

TEST(Ply, BadFilesAreRefusedNamingTheFile) {
  ScratchDir dir;
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n";
  const std::pair<std::string, std::string> cases[] = {
      {"notply", "not a PLY file"},
      {"ply\nelement vertex 1\nproperty float x\nend_header\n", "no format line"},
      {"ply\nformat ascii 1.0\nelement vertex 1\n", "no end_header"},
      {"ply\nformat utf8 1.0\nend_header\n", "unknown PLY format 'utf8'"},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "property before any element"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n", "bad PLY property"},
      {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", "bad PLY element"},
      {head + "end_header\n" + std::string(6, '\0'), "only 6 bytes follow"},
      {"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1   ", "ends early, in a vertex"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\nabc\n", "not a number"},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
       "end_header\n-3 1 2 3\n", "bad item count"},
      // A word the PLY header does not have (found by fuzz/ply_fuzz.cc, a damaged header).
      {"ply\nformat ascii 1.0\nelement vertex 1\nproprety float x\nend_header\n1\n",
       "bad PLY header line 'proprety float x'"},
  };
  int n = 0;
  for (const auto& [text, message] : cases) {
    const std::string path = dir / ("bad" + std::to_string(n++) + ".ply");
    WriteTextFile(path, text);
    EXPECT_THAT(BadInputMessage([&] { ReadPly(path); }), AllOf(HasSubstr(path), HasSubstr(message)));
  }
  EXPECT_THAT(BadInputMessage([&] { ReadPly(dir / "absent.ply"); }), HasSubstr("absent.ply"));
  EXPECT_FALSE(LooksLikePly(dir / "bad0.ply"));
  EXPECT_TRUE(LooksLikePly(dir / "bad1.ply"));
}

TEST(Ply, AFolderThatCannotBeWrittenIsBadInput) {
  ScratchDir dir;
  WriteTextFile(dir / "file", "x");
  EXPECT_THAT(BadInputMessage([&] { WritePly(dir / "file/sub/x.ply", EveryType(PlyFormat::kAscii)); }),
              HasSubstr("x.ply"));
}

}  // namespace
}  // namespace benthic
