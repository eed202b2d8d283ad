// benthic-synth's gt/poses.txt: the exact round trip, the written lines, and bad input (missing
// file, another format, a newer version, malformed lines, frames out of order).
#include "benthic/model/poses_file.h"

#include <gtest/gtest.h>

#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

TEST(PosesFile, RoundTripIsExact) {
  ScratchDir dir;
  const std::vector<Rigid3d> poses = {
      {Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.1, -2.5, 1.0 / 3)},
      {Eigen::Quaterniond(0, 1, 0, 0), Eigen::Vector3d(1e-17, 12345.678901234567, -0.7)}};
  WriteSynthPoses(poses, dir / "poses.txt");
  const std::string text = ReadTextFile(dir / "poses.txt");
  EXPECT_EQ(text.rfind("# benthic-synth poses 1\n", 0), 0u);
  EXPECT_CONTAINS(text, "\n0 1 0 0 0 0.10000000000000001 -2.5 0.33333333333333331\n");
  EXPECT_CONTAINS(text, "\n1 0 1 0 0 1.0000000000000001e-17 12345.678901234567 -0.69999999999999996\n");
  const std::vector<Rigid3d> read = ReadSynthPoses(dir / "poses.txt");
  ASSERT_EQ(read.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(read[i].rotation.coeffs(), poses[i].rotation.coeffs()) << i;
    EXPECT_EQ(read[i].translation, poses[i].translation) << i;
  }
  WriteSynthPoses({}, dir / "none.txt");
  EXPECT_TRUE(ReadSynthPoses(dir / "none.txt").empty());
}

TEST(PosesFile, ReadNormalisesTheQuaternion) {
  ScratchDir dir;
  WriteTextFile(dir / "poses.txt", "# benthic-synth poses 1\n\n# c\n0 2 0 0 0 1 2 3\n");
  const std::vector<Rigid3d> read = ReadSynthPoses(dir / "poses.txt");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].rotation.coeffs(), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(read[0].translation, Eigen::Vector3d(1, 2, 3));
}

TEST(PosesFile, BadInputNamesTheFile) {
  ScratchDir dir;
  const auto message = [&](const std::string& text) {
    WriteTextFile(dir / "poses.txt", text);
    return BadInputMessage([&] { ReadSynthPoses(dir / "poses.txt"); });
  };
  EXPECT_CONTAINS(BadInputMessage([&] { ReadSynthPoses(dir / "missing.txt"); }),
                  dir / "missing.txt: cannot be read");
  EXPECT_CONTAINS(message("0 1 0 0 0 0 0 1\n"),
                  dir / "poses.txt: not a benthic-synth poses file: its first line is "
                        "'0 1 0 0 0 0 0 1', expected '# benthic-synth poses 1'");
  EXPECT_CONTAINS(message(""), dir / "poses.txt: not a benthic-synth poses file");
  EXPECT_CONTAINS(message("# benthic-synth poses 2\n0 1 0 0 0 0 0 1\n"),
                  dir / "poses.txt: written by a newer benthic (poses file version 2; this benthic "
                        "reads version 1 and older)");
  EXPECT_CONTAINS(message("# benthic-synth poses x\n"),
                  dir / "poses.txt line 1: expected '# benthic-synth poses 1', got "
                        "'# benthic-synth poses x'");
  EXPECT_CONTAINS(message("# benthic-synth poses 0\n"), "line 1: expected");
  EXPECT_CONTAINS(message("# benthic-synth poses 1\n# c\n0 1 0 0 0 0 0\n"),
                  dir / "poses.txt line 3: expected FRAME QW QX QY QZ TX TY TZ");
  EXPECT_CONTAINS(message("# benthic-synth poses 1\n0 1 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n"),
                  dir / "poses.txt line 3: frame 2 where frame 1 was expected");
}

}  // namespace
}  // namespace benthic
