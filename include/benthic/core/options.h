#pragma once
// The options mechanism: one registration per option drives the command-line flag (CLI11),
// the YAML config key and the dump of effective options.
//
// Each stage has one options struct with a default and a comment on every field, a
// `Register(OptionRegistry&)` that names each field once, and a `Check()` that throws BadInput
// naming the bad option and value. The flag `--name` and the YAML key `name` are the same word.
// Precedence: built-in default < YAML config (--config) < command-line flag.
#include <string>
#include <variant>
#include <vector>

namespace benthic {

using OptionTarget =
    std::variant<bool*, int*, double*, std::string*, std::vector<std::string>*>;

struct OptionSpec {
  std::string name;                  // long flag without dashes; also the YAML key
  std::string help;                  // one line: what it means
  OptionTarget target;               // the struct field it sets
  std::vector<std::string> choices;  // when non-empty, the value must be one of these
  std::string group;                 // section in --help ("Common" or the stage's own)
  bool config_key = true;            // false for --config itself and one-shot actions
  bool positional = false;           // also (or only) given as bare words after the flags
  bool given_on_cli = false;         // set by parsing
};

class OptionRegistry {
 public:
  // Options added from now on are listed under `group` in --help.
  void SetGroup(std::string group) { group_ = std::move(group); }

  // Registers one option; returns its spec so that choices can be attached.
  OptionSpec& Add(std::string name, OptionTarget target, std::string help);
  OptionSpec& AddChoice(std::string name, std::string* target, std::vector<std::string> choices,
                        std::string help);

  std::vector<OptionSpec>& Options() { return options_; }
  const std::vector<OptionSpec>& Options() const { return options_; }
  const OptionSpec* Find(const std::string& name) const;

  // Applies a YAML config file: a mapping of option names to values. Keys given on the command
  // line are left alone. Throws BadInput naming the file and key for an unreadable file, an
  // unknown key, a value of the wrong type or a value outside the choices.
  void ApplyYamlFile(const std::string& path);

  // Throws BadInput when a choice option holds a value outside its choices.
  void CheckChoices() const;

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
