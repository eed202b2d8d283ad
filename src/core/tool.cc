#include "benthic/core/tool.h"

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <new>
#include <optional>
#include <iostream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project_lock.h"
#include "benthic/core/threads.h"
#include "benthic/core/version.h"

namespace benthic {

void CommonOptions::Register(OptionRegistry& r, bool with_project) {
  uses_project = with_project;
  r.SetGroup("Common options");
  if (uses_project) r.Add("project", &project, "the project directory");
  r.Add("config", &config,
        "YAML file of options; its keys are the long option names, at the top level or in the "
        "section named by the stage, which wins")
      .config_key = false;
  r.Add("threads", &threads, "worker threads; 0 uses one per core").AtLeast(0);
  r.Add("force", &force, "overwrite or redo what already exists");
  r.AddChoice("progress", &progress, {"auto", "bar", "jsonl", "none"},
              "progress display: auto (a bar on a terminal), bar, jsonl (JSON lines on stdout), "
              "none");
  r.AddChoice("log-level", &log_level, {"trace", "debug", "info", "warn", "error", "off"},
              "how much to log on stderr");
  r.Add("dump-config", &dump_config, "print the effective options as YAML and exit")
      .config_key = false;
  if (uses_project) {
    r.Add("status", &status,
          "print whether this stage is up to date in --project (one JSON line: stage, "
          "up_to_date, reason) and exit; nothing is written")
        .config_key = false;
  }
}

void CommonOptions::Check() const {
  if (uses_project && project.empty()) {
    throw BadInput("--project is required: the project directory");
  }
}

std::vector<std::string> CommonOptionNames() {
  OptionRegistry registry;
  CommonOptions common;
  common.Register(registry);
  std::vector<std::string> names;
  for (const OptionSpec& spec : registry.Options()) names.push_back(spec.name);
  return names;
}

namespace {

// The --help text of an option: its help, and the range it allows (choices show in the type:
// TEXT:{m,cm,mm}).
std::string CliHelp(const OptionSpec& spec) {
  if (!spec.choices.empty() || !spec.bounds.Any()) return spec.help;
  return spec.help + "; must be " + AllowedText(spec);
}

// Adds one option to CLI11 without a check of its own: the registry checks every value after
// the config file is applied (OptionRegistry::CheckValues), so the flag and the key say alike.
void AddToCli(CLI::App& app, OptionSpec& spec) {
  const std::string flag = "--" + spec.name;
  const std::string help = CliHelp(spec);
  CLI::Option* option = std::visit(
      [&](auto* target) -> CLI::Option* {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, bool>) {
          return app.add_flag(flag, *target, help)
              ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          // Repeated flags accumulate; a positional list also takes the bare words.
          return app.add_option(spec.positional ? flag + "," + spec.name : flag, *target, help);
        } else {  // a repeated flag: the last one wins, as in most Unix tools
          return app.add_option(flag, *target, help)
              ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
        }
      },
      spec.target);
  option->group(spec.group);
  option->default_str(OptionValueText(spec.target));
  if (!spec.choices.empty()) {
    std::string choices;
    for (const auto& c : spec.choices) choices += (choices.empty() ? "" : ",") + c;
    option->type_name(option->get_type_name() + ":{" + choices + "}");
  }
}

int Fail(const ToolInfo& info, int code, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\n", info.executable.c_str(), message.c_str());
  return code;
}

}  // namespace

namespace {

// The tool's command line: every registered option as a flag.
void SetUpCli(CLI::App& app, const ToolInfo& info, OptionRegistry& registry) {
  app.set_version_flag("--version", std::string(info.executable) + " " + kVersion);
  app.get_formatter()->column_width(34);
  for (auto& spec : registry.Options()) AddToCli(app, spec);
}

// After the flags are parsed: the config file under them, and every value checked against its
// registration (BadInput); returns the effective options as JSON.
std::string ApplyAndCheck(CLI::App& app, const ToolInfo& info, OptionRegistry& registry,
                          const CommonOptions& common) {
  for (auto& spec : registry.Options()) {
    spec.given_on_cli = app.get_option("--" + spec.name)->count() > 0;
  }
  if (!common.config.empty()) registry.ApplyYamlFile(common.config, info.stage);
  registry.CheckValues();
  return registry.ToJson();
}

}  // namespace

std::string ParseToolArguments(const std::vector<std::string>& args, const ToolInfo& info,
                               OptionRegistry& registry, CommonOptions& common,
                               const std::function<void()>& check) {
  CLI::App app(info.summary, info.executable);
  SetUpCli(app, info, registry);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them backwards
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw BadInput(info.executable + ": " + e.what());
  }
  const std::string json = ApplyAndCheck(app, info, registry, common);
  common.Check();
  check();
  return json;
}

int RunToolWithRegistry(int argc, char** argv, const ToolInfo& info, OptionRegistry& registry,
                        CommonOptions& common, const std::function<void()>& check,
                        const std::function<void(ToolContext&)>& run) {
  // A file size limit (ulimit -f) then fails the write with EFBIG, which the writers report,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app(info.summary, info.executable);
  SetUpCli(app, info, registry);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitSuccess;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return kExitSuccess;
  } catch (const CLI::ParseError& e) {
    return Fail(info, kExitBadInput, std::string(e.what()) + " (see --help)");
  }

  RunInfo run_info{info.stage, UtcNowIso8601(), ""};
  try {
    const std::string options_json = ApplyAndCheck(app, info, registry, common);
    SetUpLogging(common.log_level);
    if (common.dump_config) {
      std::cout << registry.ToYaml();
      return kExitSuccess;
    }
    common.Check();
    check();
    run_info.options_json = options_json;
    if (common.status) {
      std::cout << StageStatusJson(info.stage,
                                   StatusOf(info, common.project, run_info.options_json))
                << std::endl;
      return kExitSuccess;
    }

    // One writer at a time: held until the tool ends (a second run refuses, exit 2).
    std::optional<ProjectLock> lock;
    if (info.uses_project) {
      lock.emplace(common.project, info.executable, info.creates_project, info.lock_file);
      // Under the lock no other run writes here: a killed run's temporaries go.
      if (const int removed = RemoveStaleTemporariesIn(common.project); removed > 0) {
        spdlog::info("removed {} temporary file(s) a killed run left in {}", removed,
                     common.project);
      }
    }
    ThreadLimit threads(common.threads);
    const ProgressStyle style = ResolveProgressStyle(common.progress, stderr);
    auto sink = MakeProgressSink(style, style == ProgressStyle::kJsonLines ? stdout : stderr);
    ToolContext context{common, *sink, run_info};
    spdlog::debug("{} {} with {} threads", info.executable, kVersion, threads.Count());
    run(context);
    return kExitSuccess;
  } catch (const BadInput& e) {
    return Fail(info, kExitBadInput, e.what());
  } catch (const EnvironmentError& e) {
    return Fail(info, kExitFailure, e.what());
  } catch (const InternalError& e) {
    return Fail(info, kExitFailure, std::string("internal error: ") + e.what());
  } catch (const std::bad_alloc&) {
    return Fail(info, kExitFailure, "out of memory (the inputs need more memory than this "
                                    "machine gave; try fewer --threads or smaller inputs)");
  } catch (const std::exception& e) {
    return Fail(info, kExitFailure, e.what());
  }
}

StageRunRow CompletedStageRun(const RunInfo& run, const std::string& inputs_digest,
                              const std::string& message) {
  StageRunRow row;
  row.stage = run.stage;
  row.started_at = run.started_at;
  row.ended_at = UtcNowIso8601();
  row.outcome = "success";
  row.options_json = run.options_json;
  row.inputs_digest = inputs_digest;
  row.benthic_version = kVersion;
  row.message = message;
  return row;
}

}  // namespace benthic
