#include "benthic/core/options.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;
using testing::WriteTextFile;

// A stage's options struct with one field of every type.
struct SampleOptions {
  bool flag = false;
  int threads = 4;
  double ratio = 0.75;
  std::string name = "plain";
  std::string mode = "fast";
  std::vector<std::string> files = {"a.yml"};

  void Register(OptionRegistry& r) {
    r.Add("flag", &flag, "a boolean");
    r.Add("threads", &threads, "an integer");
    r.Add("ratio", &ratio, "a number");
    r.Add("name", &name, "a string");
    r.AddChoice("mode", &mode, {"fast", "slow"}, "a choice");
    r.Add("files", &files, "a list");
  }
};

// Registers SampleOptions and returns the registry.
struct Fixture {
  SampleOptions options;
  OptionRegistry registry;
  Fixture() { options.Register(registry); }
};

std::string BadInputMessage(OptionRegistry& registry, const std::string& path) {
  try {
    registry.ApplyYamlFile(path);
  } catch (const BadInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "ApplyYamlFile(" << path << ") did not throw BadInput";
  return "";
}

TEST(OptionRegistry, RegistersEveryType) {
  Fixture f;
  ASSERT_EQ(f.registry.Options().size(), 6u);
  const char* names[] = {"flag", "threads", "ratio", "name", "mode", "files"};
  for (const char* name : names) {
    const OptionSpec* spec = f.registry.Find(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->name, name);
    EXPECT_TRUE(spec->config_key);
    EXPECT_FALSE(spec->given_on_cli);
  }
  EXPECT_TRUE(std::holds_alternative<bool*>(f.registry.Find("flag")->target));
  EXPECT_TRUE(std::holds_alternative<int*>(f.registry.Find("threads")->target));
  EXPECT_TRUE(std::holds_alternative<double*>(f.registry.Find("ratio")->target));
  EXPECT_TRUE(std::holds_alternative<std::string*>(f.registry.Find("name")->target));
  EXPECT_TRUE(std::holds_alternative<std::vector<std::string>*>(f.registry.Find("files")->target));
  EXPECT_EQ(f.registry.Find("mode")->choices, (std::vector<std::string>{"fast", "slow"}));
  EXPECT_EQ(f.registry.Find("nope"), nullptr);
}

TEST(OptionRegistry, GroupIsRecorded) {
  OptionRegistry registry;
  int a = 0, b = 0;
  registry.SetGroup("First");
  registry.Add("a", &a, "");
  registry.SetGroup("Second");
  registry.Add("b", &b, "");
  EXPECT_EQ(registry.Find("a")->group, "First");
  EXPECT_EQ(registry.Find("b")->group, "Second");
}

TEST(OptionRegistry, SameNameTwiceIsInternalError) {
  OptionRegistry registry;
  int a = 0, b = 0;
  registry.Add("same", &a, "first");
  EXPECT_THROW(registry.Add("same", &b, "second"), InternalError);
}

TEST(OptionValueText, FormatsEveryType) {
  SampleOptions o;
  EXPECT_EQ(OptionValueText(&o.flag), "false");
  EXPECT_EQ(OptionValueText(&o.threads), "4");
  EXPECT_EQ(OptionValueText(&o.ratio), "0.75");
  EXPECT_EQ(OptionValueText(&o.name), "plain");
  EXPECT_EQ(OptionValueText(&o.files), "[\"a.yml\"]");
}

TEST(ApplyYamlFile, SetsEveryType) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml",
                "flag: true\nthreads: 9\nratio: 2.5\nname: hello\nmode: slow\n"
                "files: [x.yml, y.yml]\n");
  Fixture f;
  f.registry.ApplyYamlFile(dir / "c.yml");
  EXPECT_TRUE(f.options.flag);
  EXPECT_EQ(f.options.threads, 9);
  EXPECT_DOUBLE_EQ(f.options.ratio, 2.5);
  EXPECT_EQ(f.options.name, "hello");
  EXPECT_EQ(f.options.mode, "slow");
  EXPECT_EQ(f.options.files, (std::vector<std::string>{"x.yml", "y.yml"}));
}

TEST(ApplyYamlFile, ScalarForListIsOneElement) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "files: only.yml\n");
  Fixture f;
  f.registry.ApplyYamlFile(dir / "c.yml");
  EXPECT_EQ(f.options.files, (std::vector<std::string>{"only.yml"}));
}

TEST(ApplyYamlFile, KeysGivenOnCliAreLeftAlone) {
  ScratchDir dir;
  WriteTextFile(dir / "c.yml", "threads: 9\nname: from-yaml\n");
  Fixture f;
  f.options.threads = 3;  // as if parsed from --threads 3
  for (auto& spec : f.registry.Options()) spec.given_on_cli = spec.name == "threads";
  f.registry.ApplyYamlFile(dir / "c.yml");
  EXPECT_EQ(f.options.threads, 3);
  EXPECT_EQ(f.options.name, "from-yaml");
}

TEST(ApplyYamlFile, UnknownKeyNamesFileAndKey) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "threads: 2\nbogus_key: 1\n");
  Fixture f;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("bogus_key"), std::string::npos) << message;
}

TEST(ApplyYamlFile, NonConfigKeyIsUnknown) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "config: other.yml\n");
  Fixture f;
  std::string config;
  f.registry.Add("config", &config, "not a key").config_key = false;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find("'config'"), std::string::npos) << message;
}

TEST(ApplyYamlFile, WrongTypeNamesFileAndKey) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "threads: abc\n");
  Fixture f;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("threads"), std::string::npos) << message;
  EXPECT_EQ(f.options.threads, 4);
}

TEST(ApplyYamlFile, OtherWrongTypesAreBadInput) {
  ScratchDir dir;
  const std::vector<std::string> bad = {"threads: 2.5\n", "ratio: fast\n", "flag: maybe\n",
                                        "name: [a, b]\n", "files: {a: b}\n"};
  for (const auto& text : bad) {
    WriteTextFile(dir / "c.yml", text);
    Fixture f;
    EXPECT_THROW(f.registry.ApplyYamlFile(dir / "c.yml"), BadInput) << text;
  }
}

TEST(ApplyYamlFile, ChoiceOutsideListIsBadInput) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "mode: medium\n");
  Fixture f;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("mode"), std::string::npos) << message;
  EXPECT_NE(message.find("medium"), std::string::npos) << message;
}

TEST(ApplyYamlFile, EmptyFileChangesNothing) {
  ScratchDir dir;
  WriteTextFile(dir / "empty.yml", "");
  WriteTextFile(dir / "comment.yml", "# nothing here\n");
  for (const char* name : {"empty.yml", "comment.yml"}) {
    Fixture f;
    EXPECT_NO_THROW(f.registry.ApplyYamlFile(dir / name)) << name;
    EXPECT_EQ(f.registry.ToJson(), Fixture().registry.ToJson()) << name;
  }
}

TEST(ApplyYamlFile, NonMappingIsBadInput) {
  ScratchDir dir;
  for (const char* text : {"- a\n- b\n", "just a scalar\n"}) {
    const std::string path = dir / "c.yml";
    WriteTextFile(path, text);
    Fixture f;
    const std::string message = BadInputMessage(f.registry, path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
}

TEST(ApplyYamlFile, InvalidYamlIsBadInput) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "threads: [1, 2\n");
  Fixture f;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(ApplyYamlFile, MissingFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "absent.yml";
  Fixture f;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(ApplyYamlFile, AKeyGivenTwiceIsBadInput) {
  ScratchDir dir;
  const std::string path = dir / "c.yml";
  WriteTextFile(path, "threads: 2\nratio: 0.5\nthreads: 3\n");
  Fixture f;
  const std::string message = BadInputMessage(f.registry, path);
  EXPECT_NE(message.find(path + ": key 'threads' is given twice"), std::string::npos) << message;
}

// A folder (or a device) named as the config file was a raw stream error, exit 1.
TEST(ApplyYamlFile, AFolderOrADeviceIsBadInputNamingIt) {
  ScratchDir dir;
  Fixture f;
  const std::string folder = BadInputMessage(f.registry, dir.Path());
  EXPECT_NE(folder.find(dir.Path() + ": a folder, not a config file"), std::string::npos) << folder;
  Fixture g;
  const std::string device = BadInputMessage(g.registry, "/dev/null/x");
  EXPECT_NE(device.find("/dev/null/x"), std::string::npos) << device;
}

TEST(CheckValues, RejectsValueOutsideList) {
  Fixture f;
  EXPECT_NO_THROW(f.registry.CheckValues());
  f.options.mode = "medium";
  try {
    f.registry.CheckValues();
    FAIL() << "no BadInput";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("--mode"), std::string::npos) << e.what();
  }
}

TEST(ToYaml, RoundTripReproducesValues) {
  Fixture f;
  f.options.flag = true;
  f.options.threads = -17;
  f.options.ratio = 1.0 / 3.0;
  f.options.name = "key: \"quoted\" 'single' # not a comment";
  f.options.mode = "slow";
  f.options.files = {"with: colon", "with \"quote\"", "", "plain"};
  ScratchDir dir;
  WriteTextFile(dir / "dump.yml", f.registry.ToYaml());

  Fixture g;
  g.registry.ApplyYamlFile(dir / "dump.yml");
  EXPECT_EQ(g.options.flag, f.options.flag);
  EXPECT_EQ(g.options.threads, f.options.threads);
  EXPECT_EQ(g.options.ratio, f.options.ratio) << f.registry.ToYaml();
  EXPECT_EQ(g.options.name, f.options.name);
  EXPECT_EQ(g.options.mode, f.options.mode);
  EXPECT_EQ(g.options.files, f.options.files);
  EXPECT_EQ(g.registry.ToJson(), f.registry.ToJson());
}

TEST(ToYaml, EmptyListRoundTrips) {
  Fixture f;
  f.options.files.clear();
  ScratchDir dir;
  WriteTextFile(dir / "dump.yml", f.registry.ToYaml());
  Fixture g;
  g.registry.ApplyYamlFile(dir / "dump.yml");
  EXPECT_TRUE(g.options.files.empty());
}

TEST(ToYaml, HasHelpCommentsAndSkipsNonConfigKeys) {
  Fixture f;
  std::string config = "c.yml";
  f.registry.Add("config", &config, "the config file").config_key = false;
  const std::string yaml = f.registry.ToYaml();
  EXPECT_NE(yaml.find("# an integer"), std::string::npos) << yaml;
  const YAML::Node root = YAML::Load(yaml);
  ASSERT_TRUE(root.IsMap());
  EXPECT_EQ(root.size(), 6u);
  EXPECT_FALSE(root["config"]);
  EXPECT_EQ(root["threads"].as<int>(), 4);
}

// A byte that is not UTF-8 in a path or a label (Linux paths are bytes) threw nlohmann's raw
// type_error (exit 1): it is kept, written as U+FFFD.
TEST(ToJson, ABytesThatIsNotUtf8IsReplacedNotThrown) {
  OptionRegistry registry;
  std::string path = "survey/caf\xe9.png";
  std::vector<std::string> list = {"a\xff"};
  registry.Add("path", &path, "a path");
  registry.Add("list", &list, "a list");
  const auto j = nlohmann::json::parse(registry.ToJson());
  EXPECT_EQ(j["path"].get<std::string>(), "survey/caf\xef\xbf\xbd.png");
  EXPECT_EQ(j["list"][0].get<std::string>(), "a\xef\xbf\xbd");
  EXPECT_NO_THROW(registry.ToYaml());
}

TEST(ToJson, HasEveryConfigKeyWithItsType) {
  Fixture f;
  std::string config = "c.yml";
  f.registry.Add("config", &config, "the config file").config_key = false;
  const auto j = nlohmann::json::parse(f.registry.ToJson());
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.size(), 6u);
  EXPECT_FALSE(j.contains("config"));
  ASSERT_TRUE(j["flag"].is_boolean());
  EXPECT_EQ(j["flag"].get<bool>(), false);
  ASSERT_TRUE(j["threads"].is_number_integer());
  EXPECT_EQ(j["threads"].get<int>(), 4);
  ASSERT_TRUE(j["ratio"].is_number_float());
  EXPECT_DOUBLE_EQ(j["ratio"].get<double>(), 0.75);
  ASSERT_TRUE(j["name"].is_string());
  EXPECT_EQ(j["name"].get<std::string>(), "plain");
  ASSERT_TRUE(j["mode"].is_string());
  EXPECT_EQ(j["mode"].get<std::string>(), "fast");
  ASSERT_TRUE(j["files"].is_array());
  EXPECT_EQ(j["files"].get<std::vector<std::string>>(), std::vector<std::string>{"a.yml"});
}

}  // namespace
}  // namespace benthic
