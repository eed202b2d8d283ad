#pragma once
// The options mechanism: one registration per option drives the command-line flag (CLI11),
// the YAML config key, the check of its value, its --help line and the dump of effective
// options.
//
// Each stage has one options struct with a default and a comment on every field, and a
// `Register(OptionRegistry&)` that names each field once, with the values it allows: choices
// (`AddChoice`) or a numeric range (`r.Add("trees", &trees, "...").Range(1, 32)`). The registry
// checks every value after parsing, and --help shows what is allowed. Checks that involve
// several options (or parse a value) stay in the struct's `Check()`, which throws BadInput
// naming the bad option and value. The flag `--name` and the YAML key `name` are the same word.
// Precedence: built-in default < YAML config (--config) < command-line flag.
//
// A config file is a YAML mapping of option names to values (they apply to every tool that
// reads the file) and, beside them, at most one mapping per stage, named by the stage
// (ToolInfo::stage: init, colour, features, match, sfm, eval, ...), which only that stage's
// tool applies, over the top-level keys:
//
//   threads: 8
//   sfm:
//     max-error: 2
//   eval:
//     max-distance: 0.05
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace benthic {

using OptionTarget =
    std::variant<bool*, int*, double*, std::string*, std::vector<std::string>*>;

// The numeric range an int or double option allows; each end may be absent, open or closed.
struct OptionBounds {
  std::optional<double> low, high;
  bool low_open = false, high_open = false;

  bool Any() const { return low || high; }
};

struct OptionSpec {
  std::string name;                  // long flag without dashes; also the YAML key
  std::string help;                  // one line: what it means
  OptionTarget target;               // the struct field it sets
  std::vector<std::string> choices;  // when non-empty, the value must be one of these
  OptionBounds bounds;               // int and double options: the values allowed
  std::string group;                 // section in --help ("Common" or the stage's own)
  bool config_key = true;            // false for --config itself and one-shot actions
  bool positional = false;           // also (or only) given as bare words after the flags
  bool given_on_cli = false;         // set by parsing

  // Bounds of an int or double option (InternalError on other types); they chain:
  // `.Above(0).AtMost(1)` is (0, 1]. A double option with any bound must also be finite (NaN
  // and infinities are refused). On an int option an open end becomes the next whole number.
  OptionSpec& AtLeast(double low);             // [low, ...
  OptionSpec& Above(double low);               // (low, ...
  OptionSpec& AtMost(double high);             // ..., high]
  OptionSpec& Below(double high);              // ..., high)
  OptionSpec& Range(double low, double high);  // [low, high]
  OptionSpec& Positive() { return Above(0); }  // (0, ...: for an int, at least 1
};

// What an option allows, as its messages and --help say it after "must be": "at least 1",
// "above 0", "in (0, 1]", "from 1 to 64", "one of fast, slow"; empty when anything goes.
std::string AllowedText(const OptionSpec& spec);

// Empty when the option's current value is allowed, else "must be <allowed>, got <value>".
std::string ValueProblem(const OptionSpec& spec);

// The stage names (ToolInfo::stage) that a config file may hold a section for.
const std::vector<std::string>& ConfigSectionNames();

class OptionRegistry {
 public:
  // Options added from now on are listed under `group` in --help.
  void SetGroup(std::string group) { group_ = std::move(group); }

  // Registers one option; returns its spec so that choices and bounds can be attached.
  OptionSpec& Add(std::string name, OptionTarget target, std::string help);
  OptionSpec& AddChoice(std::string name, std::string* target, std::vector<std::string> choices,
                        std::string help);

  std::vector<OptionSpec>& Options() { return options_; }
  const std::vector<OptionSpec>& Options() const { return options_; }
  const OptionSpec* Find(const std::string& name) const;

  // Applies a YAML config file: its top-level option keys, then the keys of the section named
  // `stage` (when there is one). Sections of other stages are skipped unread; keys given on
  // the command line are left alone. Throws BadInput naming the file (and the section) and
  // the key for an unreadable file, an unknown key, a section that is not a mapping, a value of
  // the wrong type or a value the option does not allow.
  void ApplyYamlFile(const std::string& path, const std::string& stage = "");

  // Throws BadInput, naming the option (--name), when a value is one the option does not
  // allow (outside its choices or its range).
  void CheckValues() const;

  // The effective options: YAML (a valid --config file, each value followed by its help as a
  // comment) and JSON (recorded in stage_runs).
  std::string ToYaml() const;
  std::string ToJson() const;

 private:
  std::vector<OptionSpec> options_;
  std::string group_ = "Options";
};

// The text of an option's current value, as --help shows its default and YAML would write it.
std::string OptionValueText(const OptionTarget& target);

}  // namespace benthic
