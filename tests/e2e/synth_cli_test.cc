// benthic-synth as a user runs it: bad input gives exit 2 and a clear message; its output is a
// survey that benthic-init turns into a project.
#include <gtest/gtest.h>

#include <filesystem>

#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

std::string Synth(const std::string& args) {
  return Quote(Tool("benthic-synth")) + " --progress none " + args;
}

TEST(SynthCli, BadInput) {
  ScratchDir dir;
  const std::string out = " --out " + Quote(dir / "s");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--scene reef" + out, "--scene"},
      {"--rig gopro" + out, "--rig"},
      {"--scale 0" + out, "--scale must be in (0, 4]"},
      {"--scale -1" + out, "--scale must be in (0, 4]"},
      {"--frames -3" + out, "--frames"},
      {"--samples 0" + out, "--samples"},
      {"--scene tank", "--out is required"},
      {"--water murky" + out, "--water"},
  };
  for (const auto& [args, needle] : cases) {
    const CommandResult r = RunCommand(Synth(args));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "s"));
  const CommandResult help = RunCommand(Synth("--help"));
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.out.find("--project"), std::string::npos) << "benthic-synth has no project";
  for (const char* option : {"--scene", "--rig", "--out", "--seed INT=7", "--frames", "--scale",
                             "--water", "--samples", "--shadows", "--port"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}

TEST(SynthCli, ExistingOutputNeedsForceAndIsReplacedWhole) {
  ScratchDir dir;
  fs::create_directories(dir / "s");
  WriteTextFile(dir / "s/old.txt", "from before");
  const std::string args = "--scene plane --scale 0.1 --frames 2 --out " + Quote(dir / "s");
  const CommandResult refused = RunCommand(Synth(args));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("already exists; pass --force"), std::string::npos) << refused.err;
  EXPECT_EQ(ReadTextFile(dir / "s/old.txt"), "from before");
  ASSERT_EQ(RunCommand(Synth(args + " --force")).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "s/old.txt"));
  EXPECT_TRUE(fs::exists(dir / "s/left/0001.png"));
  for (const auto& entry : fs::directory_iterator(dir.Path())) {  // no staging folder left
    EXPECT_EQ(entry.path().filename(), "s") << entry.path();
  }
}

TEST(SynthCli, OutputWithATrailingSlash) {
  ScratchDir dir;
  const std::string args = "--scene plane --scale 0.05 --frames 2 --out " + Quote(dir / "s/");
  const CommandResult r = RunCommand(Synth(args));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "s/left/0000.png"));
  ASSERT_EQ(RunCommand(Synth(args + " --force")).exit_code, 0);
  EXPECT_EQ(FileNames(dir.Path()).count("s/scene.yaml"), 1u);
  for (const auto& name : FileNames(dir / "s")) {
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
  }
}

TEST(SynthCli, SurveyBecomesAProject) {
  ScratchDir dir;
  const std::string survey = dir / "tank";
  const CommandResult synth =
      RunCommand(Synth("--scene tank --rig lowcost --scale 0.25 --frames 3 --out " + Quote(survey)));
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  const CommandResult init = RunCommand(
      Quote(Tool("benthic-init")) + " --project " + Quote(dir / "p") + " --left " +
      Quote(survey + "/left") + " --right " + Quote(survey + "/right") + " --calibration " +
      Quote(survey + "/calibration.yaml") + " --verify full --progress none");
  ASSERT_EQ(init.exit_code, 0) << init.err;
  Database db = Database::Open(DatabasePathOf(dir / "p"));
  EXPECT_EQ(db.ReadFrames().size(), 3u);
  EXPECT_EQ(db.ReadImages()[1].name, "right/0000.jpg");
  EXPECT_EQ(db.ReadCameras()[0].width, 169);  // 676 x 0.25
  EXPECT_NEAR(db.ReadRigs()[0].baseline_m, 0.15 * 1.01, 0.002);  // the given, not the true, one
}

}  // namespace
}  // namespace benthic
