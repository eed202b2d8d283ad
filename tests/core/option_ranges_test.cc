// The ranges declared on int and double options: what they allow, the messages and the text
// that --help and the YAML dump show.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "benthic/core/error.h"
#include "benthic/core/options.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::ScratchDir;
using testing::WriteTextFile;

// Options with one of each kind of range, and a choice.
struct RangedOptions {
  int tiles = 8;           // [1, 64]
  int count = 3;           // > 0 on an int: at least 1
  int minimum = 0;         // at least 0
  double scale = 0.5;      // (0, 1]
  double tolerance = 0.1;  // (0, 1)
  double ratio = 2;        // at most 2
  double gap = -1;         // below 0
  double loss = 1;         // > 0
  std::string mode = "fast";

  void Register(OptionRegistry& r) {
    r.Add("tiles", &tiles, "tiles").Range(1, 64);
    r.Add("count", &count, "count").Positive();
    r.Add("minimum", &minimum, "minimum").AtLeast(0);
    r.Add("scale", &scale, "scale").Above(0).AtMost(1);
    r.Add("tolerance", &tolerance, "tolerance").Above(0).Below(1);
    r.Add("ratio", &ratio, "ratio").AtMost(2);
    r.Add("gap", &gap, "gap").Below(0);
    r.Add("loss", &loss, "loss").Positive();
    r.AddChoice("mode", &mode, {"fast", "slow"}, "mode");
  }
};

struct Ranged {
  RangedOptions options;
  OptionRegistry registry;
  Ranged() { options.Register(registry); }
  const OptionSpec& Spec(const std::string& name) const { return *registry.Find(name); }
};

TEST(OptionBounds, EachKindOfEndIsRecorded) {
  Ranged r;
  const OptionBounds& scale = r.Spec("scale").bounds;
  ASSERT_TRUE(scale.low && scale.high);
  EXPECT_EQ(*scale.low, 0);
  EXPECT_TRUE(scale.low_open);
  EXPECT_EQ(*scale.high, 1);
  EXPECT_FALSE(scale.high_open);
  EXPECT_FALSE(r.Spec("ratio").bounds.low);
  EXPECT_FALSE(r.Spec("mode").bounds.Any());
}

TEST(OptionBounds, OpenEndOfAnIntBecomesTheNextWholeNumber) {
  Ranged r;
  const OptionBounds& count = r.Spec("count").bounds;
  EXPECT_EQ(*count.low, 1);
  EXPECT_FALSE(count.low_open);
  OptionRegistry registry;
  int below = 0;
  const OptionBounds& b = registry.Add("below", &below, "").Below(2.5).bounds;
  EXPECT_EQ(*b.high, 2);
  EXPECT_FALSE(b.high_open);
}

TEST(OptionBounds, OnlyNumbersTakeARange) {
  OptionRegistry registry;
  std::string text;
  bool flag = false;
  EXPECT_THROW(registry.Add("text", &text, "").AtLeast(0), InternalError);
  EXPECT_THROW(registry.Add("flag", &flag, "").Positive(), InternalError);
}

TEST(AllowedText, SaysEachRange) {
  Ranged r;
  EXPECT_EQ(AllowedText(r.Spec("tiles")), "from 1 to 64");
  EXPECT_EQ(AllowedText(r.Spec("count")), "at least 1");
  EXPECT_EQ(AllowedText(r.Spec("minimum")), "at least 0");
  EXPECT_EQ(AllowedText(r.Spec("scale")), "in (0, 1]");
  EXPECT_EQ(AllowedText(r.Spec("tolerance")), "in (0, 1)");
  EXPECT_EQ(AllowedText(r.Spec("ratio")), "at most 2");
  EXPECT_EQ(AllowedText(r.Spec("gap")), "below 0");
  EXPECT_EQ(AllowedText(r.Spec("loss")), "above 0");
  EXPECT_EQ(AllowedText(r.Spec("mode")), "one of fast, slow");
  OptionRegistry registry;
  double small = 1;
  EXPECT_EQ(AllowedText(registry.Add("small", &small, "").Range(1e-3, 0.999999)),
            "in [0.001, 0.999999]");
}

TEST(ValueProblem, DefaultsAreAllowed) {
  Ranged r;
  for (const auto& spec : r.registry.Options()) EXPECT_EQ(ValueProblem(spec), "") << spec.name;
  EXPECT_NO_THROW(r.registry.CheckValues());
}

TEST(ValueProblem, EndsAreOpenOrClosedAsDeclared) {
  Ranged r;
  const auto problem = [&](const char* name) { return ValueProblem(r.Spec(name)); };
  r.options.tiles = 1;
  EXPECT_EQ(problem("tiles"), "");
  r.options.tiles = 64;
  EXPECT_EQ(problem("tiles"), "");
  r.options.tiles = 65;
  EXPECT_EQ(problem("tiles"), "must be from 1 to 64, got 65");
  r.options.scale = 1;
  EXPECT_EQ(problem("scale"), "");
  r.options.scale = 0;
  EXPECT_EQ(problem("scale"), "must be in (0, 1], got 0");
  r.options.tolerance = 1;
  EXPECT_EQ(problem("tolerance"), "must be in (0, 1), got 1");
  r.options.count = 0;
  EXPECT_EQ(problem("count"), "must be at least 1, got 0");
  r.options.minimum = -1;
  EXPECT_EQ(problem("minimum"), "must be at least 0, got -1");
  r.options.ratio = 2.5;
  EXPECT_EQ(problem("ratio"), "must be at most 2, got 2.5");
  r.options.gap = 0;
  EXPECT_EQ(problem("gap"), "must be below 0, got 0");
  r.options.loss = 1e-300;
  EXPECT_EQ(problem("loss"), "");
  r.options.mode = "medium";
  EXPECT_EQ(problem("mode"), "must be one of fast, slow, got 'medium'");
}

TEST(ValueProblem, ARangedDoubleMustBeFinite) {
  Ranged r;
  r.options.loss = std::nan("");
  EXPECT_EQ(ValueProblem(r.Spec("loss")), "must be a finite number above 0, got nan");
  r.options.loss = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ValueProblem(r.Spec("loss")), "must be a finite number above 0, got inf");
  r.options.gap = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(ValueProblem(r.Spec("gap")), "must be a finite number below 0, got -inf");
  // Without a range, any number goes.
  OptionRegistry registry;
  double any = std::nan("");
  EXPECT_EQ(ValueProblem(registry.Add("any", &any, "")), "");
}

TEST(CheckValues, NamesTheOptionTheValueAndTheRange) {
  Ranged r;
  r.options.tiles = 0;
  EXPECT_EQ(BadInputMessage([&] { r.registry.CheckValues(); }),
            "--tiles must be from 1 to 64, got 0");
  r.options.tiles = 8;
  r.options.scale = -1;
  EXPECT_EQ(BadInputMessage([&] { r.registry.CheckValues(); }),
            "--scale must be in (0, 1], got -1");
  r.options.scale = 1;
  r.options.mode = "medium";
  EXPECT_EQ(BadInputMessage([&] { r.registry.CheckValues(); }),
            "--mode must be one of fast, slow, got 'medium'");
}

TEST(ApplyYamlFile, ValueOutsideTheRangeNamesFileAndKey) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "tiles: 100\n");
  Ranged r;
  EXPECT_EQ(BadInputMessage([&] { r.registry.ApplyYamlFile(path); }),
            path + ": key 'tiles' must be from 1 to 64, got 100");
  WriteTextFile(path, "scale: .nan\n");
  EXPECT_EQ(BadInputMessage([&] { r.registry.ApplyYamlFile(path); }),
            path + ": key 'scale' must be a finite number in (0, 1], got nan");
  WriteTextFile(path, "mode: medium\n");
  EXPECT_EQ(BadInputMessage([&] { r.registry.ApplyYamlFile(path); }),
            path + ": key 'mode' must be one of fast, slow, got 'medium'");
}

TEST(ApplyYamlFile, ValuesInsideTheRangeAreSet) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "tiles: 64\nscale: 1\ngap: -0.5\n");
  Ranged r;
  r.registry.ApplyYamlFile(dir / "c.yml");
  EXPECT_EQ(r.options.tiles, 64);
  EXPECT_EQ(r.options.scale, 1);
  EXPECT_EQ(r.options.gap, -0.5);
}

TEST(ToYaml, CommentsSayWhatIsAllowed) {
  Ranged r;
  const std::string yaml = r.registry.ToYaml();
  EXPECT_NE(yaml.find("# tiles; must be from 1 to 64"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# scale; must be in (0, 1]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# mode; must be one of fast, slow"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace benthic
