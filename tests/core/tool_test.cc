#include "benthic/core/tool.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;
using testing::WriteTextFile;

// A stage's options, as a tool would declare them.
struct TestOptions {
  int count = 3;
  std::string method = "fast";
  std::vector<std::string> inputs = {"a.yml", "b.yml"};

  void Register(OptionRegistry& r) {
    r.Add("count", &count, "how many");
    r.AddChoice("method", &method, {"fast", "slow"}, "which method");
    r.Add("inputs", &inputs, "input files");
  }
  void Check() const {
    if (count < 0) throw BadInput("--count is " + std::to_string(count) + "; it must be >= 0");
  }
};

struct ToolResult {
  int code = -1;
  std::string out;
  std::string err;
};

const ToolInfo kInfo{"benthic-test", "test", "Runs nothing, for the tests."};

// Runs RunTool with `args` (after the program name), capturing stdout and stderr.
ToolResult RunWith(const std::vector<std::string>& args, TestOptions& options,
                   const std::function<void(ToolContext&)>& run, bool drop_logger = true,
                   const ToolInfo& info = kInfo) {
  // SetUpLogging registers the logger "benthic" on every call; a process that runs two tools
  // must drop it in between (see the RunsTwiceInOneProcess test).
  if (drop_logger) spdlog::drop("benthic");
  std::vector<std::string> storage = {info.executable};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  ToolResult result;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  result.code = RunTool(static_cast<int>(storage.size()), argv.data(), info, options, run);
  result.out = ::testing::internal::GetCapturedStdout();
  result.err = ::testing::internal::GetCapturedStderr();
  if (spdlog::default_logger_raw() == nullptr) {  // dropped and not set up again
    spdlog::set_default_logger(
        std::make_shared<spdlog::logger>("", std::make_shared<spdlog::sinks::stderr_sink_mt>()));
  }
  return result;
}

ToolResult RunWith(const std::vector<std::string>& args, TestOptions& options) {
  return RunWith(args, options, [](ToolContext&) {});
}

// The line of --help that mentions `flag`.
std::string HelpLine(const std::string& help, const std::string& flag) {
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find(flag);
    if (at != std::string::npos && at + flag.size() < line.size() &&
        (line[at + flag.size()] == ' ' || line[at + flag.size()] == '=')) {
      return line;
    }
  }
  return "";
}

TEST(RunTool, HelpListsEveryOptionWithItsDefault) {
  TestOptions options;
  bool ran = false;
  const auto r = RunWith({"--help"}, options, [&](ToolContext&) { ran = true; });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(ran);
  for (const char* flag : {"--project", "--config", "--threads", "--force", "--progress",
                           "--log-level", "--dump-config", "--count", "--method", "--inputs"}) {
    EXPECT_NE(HelpLine(r.out, flag), "") << flag << " missing from\n" << r.out;
  }
  // CLI11 shows each default after '='.
  EXPECT_NE(HelpLine(r.out, "--count").find("=3"), std::string::npos) << r.out;
  EXPECT_NE(HelpLine(r.out, "--method").find("=fast"), std::string::npos) << r.out;
  EXPECT_NE(HelpLine(r.out, "--inputs").find("=[\"a.yml\", \"b.yml\"]"), std::string::npos)
      << r.out;
  EXPECT_NE(HelpLine(r.out, "--threads").find("=0"), std::string::npos) << r.out;
  EXPECT_NE(HelpLine(r.out, "--progress").find("=auto"), std::string::npos) << r.out;
  EXPECT_NE(HelpLine(r.out, "--log-level").find("=info"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Runs nothing, for the tests."), std::string::npos) << r.out;
}

TEST(RunTool, RunsWithTheParsedOptions) {
  ScratchDir dir;
  TestOptions options;
  int seen_count = -1, seen_threads = -1;
  const auto r = RunWith({"--project", dir.Path(), "--count", "5", "--threads", "2", "--inputs",
                          "x", "y", "z", "--progress", "none"},
                         options, [&](ToolContext& ctx) {
                           seen_count = options.count;
                           seen_threads = ctx.common.threads;
                           EXPECT_EQ(ctx.common.project, dir.Path());
                           EXPECT_EQ(ctx.run.stage, "test");
                           EXPECT_FALSE(ctx.run.started_at.empty());
                         });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(seen_count, 5);
  EXPECT_EQ(seen_threads, 2);
  EXPECT_EQ(options.inputs, (std::vector<std::string>{"x", "y", "z"}));
}

TEST(RunTool, UnknownFlagIsExitTwo) {
  TestOptions options;
  bool ran = false;
  const auto r =
      RunWith({"--project", "p", "--no-such-flag"}, options, [&](ToolContext&) { ran = true; });
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(ran);
  EXPECT_NE(r.err.find("no-such-flag"), std::string::npos) << r.err;
}

TEST(RunTool, ChoiceOutsideListIsExitTwo) {
  TestOptions options;
  EXPECT_EQ(RunWith({"--project", "p", "--method", "medium"}, options).code, 2);
}

TEST(RunTool, MissingProjectIsExitTwo) {
  TestOptions options;
  bool ran = false;
  const auto r = RunWith({"--progress", "none"}, options, [&](ToolContext&) { ran = true; });
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(ran);
  EXPECT_NE(r.err.find("--project"), std::string::npos) << r.err;
}

TEST(RunTool, ToolWithoutProjectHasNoProjectOption) {
  const ToolInfo info{"benthic-free", "free", "Works outside projects.", false};
  const auto nothing = [](ToolContext&) {};
  TestOptions options;
  EXPECT_EQ(RunWith({"--count", "1"}, options, nothing, true, info).code, 0);
  const auto r = RunWith({"--project", "p"}, options, nothing, true, info);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--project"), std::string::npos) << r.err;
  EXPECT_EQ(HelpLine(RunWith({"--help"}, options, nothing, true, info).out, "--project"), "");
}

// A list option registered as positional takes the bare words as well as its flag.
struct PositionalOptions {
  std::vector<std::string> runs;
  std::string out;
  void Register(OptionRegistry& r) {
    r.Add("runs", &runs, "the runs").positional = true;
    r.Add("out", &out, "where");
  }
  void Check() const {}
};

TEST(RunTool, PositionalListTakesBareWords) {
  const ToolInfo info{"benthic-list", "list", "Lists.", false};
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"a/", "b/", "--out", "t.md"}, {"--out", "t.md", "a/", "b/"}, {"--runs", "a/", "b/",
                                                                         "--out", "t.md"}}) {
    spdlog::drop("benthic");
    PositionalOptions options;
    std::vector<std::string> storage = {"benthic-list"};
    storage.insert(storage.end(), args.begin(), args.end());
    storage.push_back("--progress");
    storage.push_back("none");
    std::vector<char*> argv;
    for (auto& s : storage) argv.push_back(s.data());
    const int code = RunTool(static_cast<int>(argv.size()), argv.data(), info, options,
                             [](ToolContext&) {});
    EXPECT_EQ(code, 0);
    EXPECT_EQ(options.runs, (std::vector<std::string>{"a/", "b/"}));
    EXPECT_EQ(options.out, "t.md");
  }
}

TEST(RunTool, NegativeThreadsIsExitTwo) {
  TestOptions options;
  bool ran = false;
  const auto r =
      RunWith({"--project", "p", "--threads", "-1"}, options, [&](ToolContext&) { ran = true; });
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(ran);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
}

TEST(RunTool, StageCheckFailureIsExitTwo) {
  TestOptions options;
  const auto r = RunWith({"--project", "p", "--count", "-4"}, options);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--count"), std::string::npos) << r.err;
}

TEST(RunTool, BadInputFromTheStageIsExitTwo) {
  TestOptions options;
  const auto r = RunWith({"--project", "p"}, options,
                         [](ToolContext&) { throw BadInput("calib.yml: no K1"); });
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("calib.yml: no K1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("benthic-test"), std::string::npos) << r.err;
}

TEST(RunTool, InternalErrorFromTheStageIsExitOne) {
  TestOptions options;
  const auto r = RunWith({"--project", "p"}, options,
                         [](ToolContext&) { throw InternalError("broken invariant"); });
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("broken invariant"), std::string::npos) << r.err;
}

TEST(RunTool, ConfigAppliesKeysAndFlagsWin) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config, "count: 7\nmethod: slow\nthreads: 3\ninputs: [p.yml]\n");
  TestOptions options;
  int threads = -1;
  const auto r = RunWith({"--project", "p", "--config", config, "--count", "9"}, options,
                         [&](ToolContext& ctx) { threads = ctx.common.threads; });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(options.count, 9);  // the flag wins
  EXPECT_EQ(options.method, "slow");
  EXPECT_EQ(options.inputs, std::vector<std::string>{"p.yml"});
  EXPECT_EQ(threads, 3);
}

TEST(RunTool, BadConfigIsExitTwoNamingIt) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config, "count: many\n");
  TestOptions options;
  const auto r = RunWith({"--project", "p", "--config", config}, options);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(config), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("count"), std::string::npos) << r.err;
}

TEST(RunTool, DumpConfigPrintsEffectiveYaml) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config, "method: slow\nthreads: 3\n");
  TestOptions options;
  bool ran = false;
  const auto r = RunWith({"--config", config, "--count", "11", "--dump-config"}, options,
                         [&](ToolContext&) { ran = true; });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(ran);
  YAML::Node root;
  ASSERT_NO_THROW(root = YAML::Load(r.out)) << r.out;
  ASSERT_TRUE(root.IsMap()) << r.out;
  EXPECT_EQ(root["count"].as<int>(), 11);
  EXPECT_EQ(root["method"].as<std::string>(), "slow");
  EXPECT_EQ(root["threads"].as<int>(), 3);
  EXPECT_EQ(root["inputs"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"a.yml", "b.yml"}));
  EXPECT_EQ(root["progress"].as<std::string>(), "auto");
  EXPECT_FALSE(root["config"]);
  EXPECT_FALSE(root["dump-config"]);

  // The dump is itself a valid config giving the same values.
  WriteTextFile(dir / "dump.yml", r.out);
  TestOptions again;
  const auto r2 = RunWith({"--config", dir / "dump.yml", "--dump-config"}, again);
  EXPECT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(r2.out, r.out);
}

TEST(RunTool, OptionsJsonHoldsCommonAndStageOptions) {
  TestOptions options;
  std::string json;
  const auto r = RunWith({"--project", "p", "--method", "slow", "--threads", "1"}, options,
                         [&](ToolContext& ctx) { json = ctx.run.options_json; });
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(json);
  EXPECT_EQ(j["count"], 3);
  EXPECT_EQ(j["method"], "slow");
  EXPECT_EQ(j["inputs"], (std::vector<std::string>{"a.yml", "b.yml"}));
  EXPECT_EQ(j["threads"], 1);
  EXPECT_EQ(j["project"], "p");
  EXPECT_FALSE(j.contains("config"));
}

TEST(RunTool, RunsTwiceInOneProcess) {
  TestOptions first, second;
  EXPECT_EQ(RunWith({"--project", "p"}, first).code, 0);
  const auto r = RunWith(
      {"--project", "p"}, second, [](ToolContext&) {}, false);
  EXPECT_EQ(r.code, 0) << r.err;
}

// Options whose checks are all ranges on the registrations: no Check() is needed.
struct RangedOptions {
  int tiles = 8;
  double scale = 0.5;
  void Register(OptionRegistry& r) {
    r.Add("tiles", &tiles, "tiles along each side").Range(1, 64);
    r.Add("scale", &scale, "image size factor").Above(0).AtMost(1);
  }
};

ToolResult RunRanged(const std::vector<std::string>& args, RangedOptions& options) {
  spdlog::drop("benthic");
  std::vector<std::string> storage = {"benthic-ranged"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  const ToolInfo info{"benthic-ranged", "ranged", "Ranges.", false};
  ToolResult result;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  result.code = RunTool(static_cast<int>(storage.size()), argv.data(), info, options,
                        [](ToolContext&) {});
  result.out = ::testing::internal::GetCapturedStdout();
  result.err = ::testing::internal::GetCapturedStderr();
  return result;
}

TEST(RunTool, HelpShowsRangesAndChoices) {
  RangedOptions ranged;
  const auto r = RunRanged({"--help"}, ranged);
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string tiles = HelpLine(r.out, "--tiles");
  EXPECT_NE(tiles.find("INT=8"), std::string::npos) << r.out;
  EXPECT_NE(tiles.find("tiles along each side; must be from 1 to 64"), std::string::npos)
      << r.out;
  EXPECT_NE(HelpLine(r.out, "--scale").find("image size factor; must be in (0, 1]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(HelpLine(r.out, "--threads").find("INT=0"), std::string::npos) << r.out;
  EXPECT_NE(HelpLine(r.out, "--threads").find("must be at least 0"), std::string::npos) << r.out;
  // Choices show in the type, as CLI11 shows them.
  EXPECT_NE(HelpLine(r.out, "--progress").find("TEXT:{auto,bar,jsonl,none}=auto"),
            std::string::npos)
      << r.out;
  TestOptions options;
  const auto t = RunWith({"--help"}, options);
  EXPECT_NE(HelpLine(t.out, "--method").find("TEXT:{fast,slow}=fast"), std::string::npos)
      << t.out;
}

TEST(RunTool, ValueOutsideTheRangeIsExitTwo) {
  for (const auto& [args, message] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--tiles", "0"}, "benthic-ranged: error: --tiles must be from 1 to 64, got 0\n"},
           {{"--scale", "0"}, "benthic-ranged: error: --scale must be in (0, 1], got 0\n"},
           {{"--scale", "nan"}, "--scale"},
           {{"--threads", "-2"}, "benthic-ranged: error: --threads must be at least 0, got -2\n"},
           {{"--progress", "loud"}, "--progress must be one of auto, bar, jsonl, none, got 'loud'"}}) {
    RangedOptions options;
    const auto r = RunRanged(args, options);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  RangedOptions options;
  EXPECT_EQ(RunRanged({"--tiles", "64", "--scale", "1", "--progress", "none"}, options).code, 0);
}

TEST(RunTool, ConfigValueOutsideTheRangeNamesFileAndKey) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config, "ranged:\n  tiles: 65\n");
  RangedOptions options;
  const auto r = RunRanged({"--config", config}, options);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(config + ": key 'tiles' of section 'ranged' must be from 1 to 64, got 65"),
            std::string::npos)
      << r.err;
  // The command line's value wins and is the one checked.
  RangedOptions again;
  EXPECT_EQ(RunRanged({"--config", config, "--tiles", "3", "--progress", "none"}, again).code, 0);
  EXPECT_EQ(again.tiles, 3);
}

TEST(RunTool, ConfigSectionWinsOverTopLevelAndFlagsOverBoth) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config,
                "count: 7\nmethod: slow\nthreads: 3\n"
                "test:\n  count: 8\n  inputs: [s.yml]\n"
                "sfm:\n  count: 100\n  max-error: 2\n"
                "eval: {max-distance: 0.05}\n");
  TestOptions options;
  int threads = -1;
  auto r = RunWith({"--project", "p", "--config", config}, options,
                   [&](ToolContext& ctx) { threads = ctx.common.threads; });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(options.count, 8);  // the section wins over the top level
  EXPECT_EQ(options.method, "slow");
  EXPECT_EQ(options.inputs, std::vector<std::string>{"s.yml"});
  EXPECT_EQ(threads, 3);
  TestOptions flagged;
  r = RunWith({"--project", "p", "--config", config, "--count", "9"}, flagged);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(flagged.count, 9);  // the flag wins over both
}

TEST(RunTool, UnknownKeyInOwnSectionIsExitTwo) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config, "test:\n  count: 8\n  max-error: 2\n");
  TestOptions options;
  bool ran = false;
  const auto r = RunWith({"--project", "p", "--config", config}, options,
                         [&](ToolContext&) { ran = true; });
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(ran);
  EXPECT_NE(r.err.find(config + ": unknown key 'max-error' in section 'test'"), std::string::npos)
      << r.err;
}

TEST(RunTool, DumpConfigOfASectionedConfigIsAValidConfig) {
  ScratchDir dir;
  const std::string config = dir / "c.yml";
  WriteTextFile(config, "method: slow\ntest: {count: 12}\nsfm: {count: 1}\n");
  TestOptions options;
  const auto r = RunWith({"--config", config, "--dump-config"}, options);
  ASSERT_EQ(r.code, 0) << r.err;
  const YAML::Node root = YAML::Load(r.out);
  EXPECT_EQ(root["count"].as<int>(), 12);
  EXPECT_EQ(root["method"].as<std::string>(), "slow");
  EXPECT_NE(r.out.find("# how many"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# worker threads; 0 uses one per core; must be at least 0"),
            std::string::npos)
      << r.out;
  WriteTextFile(dir / "dump.yml", r.out);
  TestOptions again;
  const auto r2 = RunWith({"--config", dir / "dump.yml", "--dump-config"}, again);
  EXPECT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(r2.out, r.out);
}

TEST(SetUpLogging, UnknownLevelIsBadInput) { EXPECT_THROW(SetUpLogging("loud"), BadInput); }

TEST(UtcNowIso8601, HasMillisecondsAndZ) {
  const std::string now = UtcNowIso8601();
  ASSERT_EQ(now.size(), 24u) << now;
  EXPECT_EQ(now[4], '-');
  EXPECT_EQ(now[10], 'T');
  EXPECT_EQ(now[19], '.');
  EXPECT_EQ(now.back(), 'Z');
}

TEST(CompletedStageRun, IsASuccessWithAnEndTime) {
  const RunInfo run{"init", "2026-01-01T00:00:00.000Z", "{}"};
  const StageRunRow row = CompletedStageRun(run, "fnv1a64:1", "3 images");
  EXPECT_EQ(row.stage, "init");
  EXPECT_EQ(row.outcome, "success");
  EXPECT_EQ(row.started_at, run.started_at);
  EXPECT_GT(row.ended_at, run.started_at);
  EXPECT_EQ(row.message, "3 images");
  EXPECT_EQ(row.inputs_digest, "fnv1a64:1");
}

}  // namespace
}  // namespace benthic
