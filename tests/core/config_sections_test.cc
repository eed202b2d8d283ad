// Config files with one section per stage: which keys a tool applies, in which order, and
// what it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/options.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;
using testing::WriteTextFile;

// A stage's options, as stage "sfm" would declare them.
struct SampleOptions {
  int threads = 4;
  double ratio = 0.75;
  std::string name = "plain";
  std::string mode = "fast";

  void Register(OptionRegistry& r) {
    r.Add("threads", &threads, "an integer");
    r.Add("ratio", &ratio, "a number");
    r.Add("name", &name, "a string");
    r.AddChoice("mode", &mode, {"fast", "slow"}, "a choice");
  }
};

struct Fixture {
  SampleOptions options;
  OptionRegistry registry;
  Fixture() { options.Register(registry); }
};

// The message of the BadInput that applying `path` as stage sfm throws.
std::string SectionMessage(OptionRegistry& registry, const std::string& path) {
  try {
    registry.ApplyYamlFile(path, "sfm");
  } catch (const BadInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "ApplyYamlFile(" << path << ", sfm) did not throw BadInput";
  return "";
}

TEST(ConfigSections, ATopLevelValueTheOwnSectionReplacesIsNotJudged) {
  // `mode: medium` may suit another stage; this tool's own section sets its own mode.
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "mode: medium\nsfm:\n  mode: slow\n");
  Fixture f;
  f.registry.ApplyYamlFile(dir / "c.yml", "sfm");
  EXPECT_EQ(f.options.mode, "slow");
  // Left in place, it is refused, naming the file and key.
  WriteTextFile(dir / "d.yml", "mode: medium\nsfm:\n  ratio: 2\n");
  Fixture g;
  const std::string message = SectionMessage(g.registry, dir / "d.yml");
  EXPECT_NE(message.find("d.yml"), std::string::npos) << message;
  EXPECT_NE(message.find("'mode'"), std::string::npos) << message;
}

TEST(ConfigSections, OwnSectionWinsOverTopLevel) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml",
                "threads: 2\nratio: 0.5\nsfm:\n  ratio: 1.5\n  name: from-section\n");
  Fixture f;
  f.registry.ApplyYamlFile(dir / "c.yml", "sfm");
  EXPECT_EQ(f.options.threads, 2);        // top level
  EXPECT_DOUBLE_EQ(f.options.ratio, 1.5);  // the section wins
  EXPECT_EQ(f.options.name, "from-section");
  // The order in the file does not matter: the section still wins.
  WriteTextFile(dir / "d.yml", "sfm: {ratio: 1.5}\nratio: 0.5\n");
  Fixture g;
  g.registry.ApplyYamlFile(dir / "d.yml", "sfm");
  EXPECT_DOUBLE_EQ(g.options.ratio, 1.5);
}

TEST(ConfigSections, KeysGivenOnCliWinOverTheSection) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "sfm:\n  threads: 9\n  name: from-section\n");
  Fixture f;
  f.options.threads = 3;  // as if parsed from --threads 3
  for (auto& spec : f.registry.Options()) spec.given_on_cli = spec.name == "threads";
  f.registry.ApplyYamlFile(dir / "c.yml", "sfm");
  EXPECT_EQ(f.options.threads, 3);
  EXPECT_EQ(f.options.name, "from-section");
}

TEST(ConfigSections, OtherStagesSectionsAreIgnoredUnread) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml",
                "ratio: 0.5\n"
                "eval:\n  ratio: 9\n  max-distance: 0.05\n"  // unknown here, not checked
                "match: {threads: many}\n"                    // the wrong type, not read
                "synth: {}\nrun:\n");
  Fixture f;
  f.registry.ApplyYamlFile(dir / "c.yml", "sfm");
  EXPECT_DOUBLE_EQ(f.options.ratio, 0.5);
  EXPECT_EQ(f.options.threads, 4);
  // Without a stage (as ApplyYamlFile(path)), every section is another stage's.
  Fixture g;
  WriteTextFile(dir / "d.yml", "threads: 5\nsfm: {threads: 6}\n");
  g.registry.ApplyYamlFile(dir / "d.yml");
  EXPECT_EQ(g.options.threads, 5);
}

TEST(ConfigSections, UnknownKeyInOwnSectionNamesFileSectionAndKey) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "threads: 2\nsfm:\n  ratio: 1\n  max-distance: 0.05\n");
  Fixture f;
  EXPECT_EQ(SectionMessage(f.registry, path),
            path + ": unknown key 'max-distance' in section 'sfm' (the keys are the long option "
                   "names; see --help)");
  // A section does not nest.
  WriteTextFile(path, "sfm:\n  eval: {ratio: 1}\n");
  EXPECT_NE(SectionMessage(f.registry, path).find("unknown key 'eval' in section 'sfm'"),
            std::string::npos);
}

TEST(ConfigSections, BadValueInOwnSectionNamesFileSectionAndKey) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "sfm:\n  threads: many\n");
  Fixture f;
  EXPECT_EQ(SectionMessage(f.registry, path),
            path + ": key 'threads' of section 'sfm' must be an integer, got 'many'");
  WriteTextFile(path, "sfm:\n  mode: medium\n");
  EXPECT_EQ(SectionMessage(f.registry, path),
            path + ": key 'mode' of section 'sfm' must be one of fast, slow, got 'medium'");
}

TEST(ConfigSections, SectionThatIsNotAMappingIsRefused) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  for (const char* text : {"sfm: 3\n", "sfm: [ratio, 1]\n", "eval: yes\n"}) {
    WriteTextFile(path, text);
    Fixture f;
    const std::string key = std::string(text).substr(0, std::string(text).find(':'));
    EXPECT_EQ(SectionMessage(f.registry, path),
              path + ": unknown key '" + key + "': it is not an option of this tool, and as the "
                     "section of stage " + key + " it must be a mapping of option names to values")
        << text;
  }
}

TEST(ConfigSections, EmptyOwnSectionChangesNothing) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "sfm:\n  # nothing yet\n");
  Fixture f;
  EXPECT_NO_THROW(f.registry.ApplyYamlFile(dir / "c.yml", "sfm"));
  EXPECT_EQ(f.registry.ToJson(), Fixture().registry.ToJson());
}

TEST(ConfigSections, UnknownTopLevelKeyIsStillRefused) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "sfm: {ratio: 1}\nmax-distance: 0.05\n");
  Fixture f;
  EXPECT_EQ(SectionMessage(f.registry, path),
            path + ": unknown key 'max-distance' (the keys are the long option names; see --help)");
  // A mapping under a name that is no stage's is no section either.
  WriteTextFile(path, "mapper: {ratio: 1}\n");
  EXPECT_NE(SectionMessage(f.registry, path).find(": unknown key 'mapper'"), std::string::npos);
}

TEST(ConfigSections, AnOptionNamedLikeAStageTakesScalarsAndTheStageTakesMappings) {
  // benthic-eval's option `init` beside benthic-init's section `init`.
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "init: poses\n");
  WriteTextFile(dir / "d.yml", "init: {left: shots/}\n");
  OptionRegistry eval;
  std::string init = "identity";
  eval.Add("init", &init, "coarse alignment");
  eval.ApplyYamlFile(dir / "c.yml", "eval");
  EXPECT_EQ(init, "poses");
  eval.ApplyYamlFile(dir / "d.yml", "eval");  // benthic-init's section: not eval's business
  EXPECT_EQ(init, "poses");
}

TEST(ConfigSections, TheToolsOwnStageIsASectionEvenWhenNotAPipelineStage) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "test: {threads: 6}\n");
  Fixture f;
  f.registry.ApplyYamlFile(dir / "c.yml", "test");
  EXPECT_EQ(f.options.threads, 6);
  Fixture g;  // for another stage it is an unknown key
  EXPECT_NE(SectionMessage(g.registry, dir / "c.yml").find("unknown key 'test'"),
            std::string::npos);
}

TEST(ConfigSectionNames, HoldsEveryStage) {
  for (const char* stage : {"init", "colour", "features", "match", "sfm", "eval", "synth", "mvs",
                            "mesh", "texture", "run", "report"}) {
    const auto& names = ConfigSectionNames();
    EXPECT_NE(std::find(names.begin(), names.end(), stage), names.end()) << stage;
  }
}

// A value with bytes that are not UTF-8 (found by fuzz/config_fuzz.cc: --dump-config then read
// back another value) is refused naming the file and key; UTF-8 text of any script is kept.
TEST(ConfigSections, AValueThatIsNotUtf8IsRefusedNamingTheKey) {
  ScratchDir dir;
  Fixture f;
  WriteTextFile(dir / "bad.yaml", "name: \"dive \xff\xfe 3\"\n");
  const std::string message = SectionMessage(f.registry, dir / "bad.yaml");
  EXPECT_NE(message.find(dir / "bad.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("key 'name'"), std::string::npos) << message;
  EXPECT_NE(message.find("not UTF-8"), std::string::npos) << message;
  EXPECT_EQ(f.options.name, "plain");  // nothing of the bad value applied

  for (const char* overlong : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    WriteTextFile(dir / "overlong.yaml", std::string("name: \"") + overlong + "\"\n");
    EXPECT_NE(SectionMessage(f.registry, dir / "overlong.yaml").find("not UTF-8"),
              std::string::npos) << overlong;
  }
  WriteTextFile(dir / "good.yaml", "name: \"récif \xe2\x80\x94 \xf0\x9f\x90\x9f\"\n");
  f.registry.ApplyYamlFile(dir / "good.yaml", "sfm");
  EXPECT_EQ(f.options.name, "récif \xe2\x80\x94 \xf0\x9f\x90\x9f");
}

// A key that is not a name (found by fuzz/config_fuzz.cc: "? :" made yaml-cpp's own exception
// escape): BadInput naming the file and line, at the top level and in the stage's section.
TEST(ConfigSections, AKeyThatIsNotANameIsRefusedNamingTheLine) {
  ScratchDir dir;
  for (const char* text : {"threads: 2\n? :\n", "? [a, b]\n: 1\n", "sfm:\n  ? {x: 1}\n  : 2\n"}) {
    Fixture f;
    WriteTextFile(dir / "key.yaml", text);
    const std::string message = SectionMessage(f.registry, dir / "key.yaml");
    EXPECT_NE(message.find(dir / "key.yaml: line "), std::string::npos) << text << message;
    EXPECT_NE(message.find("not an option name"), std::string::npos) << text << message;
  }
}

}  // namespace
}  // namespace benthic
