// OptionRegistry::ApplyYamlFile: reading a config file's top-level keys and the tool's own
// section into the registered options (the format is described in benthic/core/options.h).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/core/options.h"
#include "overloaded.h"

namespace benthic {
namespace {

const char* TypeName(const OptionTarget& target) {
  return std::visit(Overloaded{[](bool*) { return "true or false"; },
                               [](int*) { return "an integer"; },
                               [](double*) { return "a number"; },
                               [](std::string*) { return "a string"; },
                               [](std::vector<std::string>*) { return "a list of strings"; }},
                    target);
}

// Where a value sits, for messages: "c.yml: key 'x'" or "c.yml: key 'x' of section 'sfm'".
std::string Where(const std::string& file, const std::string& section, const std::string& key) {
  return file + ": key '" + key + "'" + (section.empty() ? "" : " of section '" + section + "'");
}

// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points beyond
// U+10FFFF). A YAML file is Unicode text: a value with other bytes would not survive
// --dump-config or the run record.
bool IsUtf8(const std::string& text) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const auto* end = p + text.size();
  while (p < end) {
    const unsigned char c = *p;
    int length = 0;
    std::uint32_t code = 0;
    if (c < 0x80) {
      ++p;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      length = 2;
      code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3;
      code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4;
      code = c & 0x07;
    } else {
      return false;
    }
    if (end - p < length) return false;
    for (int i = 1; i < length; ++i) {
      if ((p[i] & 0xC0) != 0x80) return false;
      code = (code << 6) | (p[i] & 0x3F);
    }
    constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    p += length;
  }
  return true;
}

// Sets the field behind `spec` from a YAML node; throws BadInput saying `where`.
void SetFromYaml(const OptionSpec& spec, const YAML::Node& node, const std::string& where) {
  const auto fail = [&] {
    std::ostringstream value;
    value << node;
    throw BadInput(where + " must be " + TypeName(spec.target) + ", got '" + value.str() + "'");
  };
  const auto fail_text = [&] {
    throw BadInput(where + " is not UTF-8 text (a YAML file holds Unicode text; save it as "
                   "UTF-8)");
  };
  try {
    std::visit(Overloaded{[&](bool* v) { *v = node.as<bool>(); },
                          [&](int* v) { *v = node.as<int>(); },
                          [&](double* v) { *v = node.as<double>(); },
                          [&](std::string* v) {
                            if (!node.IsScalar()) fail();
                            std::string value = node.as<std::string>();
                            if (!IsUtf8(value)) fail_text();
                            *v = std::move(value);
                          },
                          [&](std::vector<std::string>* v) {
                            std::vector<std::string> value =
                                node.IsScalar() ? std::vector<std::string>{node.as<std::string>()}
                                                : node.as<std::vector<std::string>>();
                            for (const std::string& item : value) {
                              if (!IsUtf8(item)) fail_text();
                            }
                            *v = std::move(value);
                          }},
               spec.target);
  } catch (const YAML::Exception&) {
    fail();
  }
}

YAML::Node LoadConfig(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw BadInput(path + ": a folder, not a config file: --config takes a YAML file");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw BadInput(path + ": cannot read the config file (does it exist?)");
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": not valid YAML: " + e.what());
  } catch (const std::exception& e) {  // the stream's own errors (a device, a special file)
    throw BadInput(path + ": cannot read the config file: " + e.what());
  }
}

// A top-level key is a stage's section when it names a stage (or is the tool's own stage) and
// is not one of the tool's options, or is but holds a mapping: benthic-eval's option `init`
// is a string, benthic-init's section `init` a mapping.
bool IsSection(const std::string& key, const YAML::Node& value, const std::string& stage,
               const OptionSpec* spec) {
  const auto& names = ConfigSectionNames();
  if (key != stage && std::find(names.begin(), names.end(), key) == names.end()) return false;
  return spec == nullptr || !spec->config_key || value.IsMap();
}

// Where each option's value was last set from, "c.yml: key 'tiles' of section 'colour'": its
// allowed values are checked once both layers are applied, so that a top-level value the
// tool's own section replaces is never judged.
using Origins = std::map<const OptionSpec*, std::string>;

// Applies one key of the top level (`section` empty) or of the tool's own section.
void ApplyKey(const OptionRegistry& registry, const std::string& path, const std::string& section,
              const std::string& key, const YAML::Node& value, Origins& origins) {
  const OptionSpec* spec = registry.Find(key);
  if (spec == nullptr || !spec->config_key) {
    throw BadInput(path + ": unknown key '" + key + "'" +
                   (section.empty() ? "" : " in section '" + section + "'") +
                   " (the keys are the long option names; see --help)");
  }
  if (spec->given_on_cli) return;  // the command line wins
  const std::string where = Where(path, section, key);
  SetFromYaml(*spec, value, where);
  origins[spec] = where;
}

// yaml-cpp keeps a key given twice in a mapping (and the lookup takes the first): refused, so
// that a file never means two things. So is a key that is not a name (empty, a list or a
// mapping, which YAML allows after '?'): every key is a scalar after this.
void CheckNoKeyTwice(const YAML::Node& mapping, const std::string& path,
                     const std::string& section) {
  std::set<std::string> seen;
  for (const auto& item : mapping) {
    if (!item.first.IsScalar()) {
      throw BadInput(path + ": line " + std::to_string(item.first.Mark().line + 1) +
                     ": a key that is not an option name (empty, a list or a mapping)" +
                     (section.empty() ? "" : " in section '" + section + "'"));
    }
    const std::string key = item.first.as<std::string>();
    if (!seen.insert(key).second) {
      throw BadInput(path + ": key '" + key + "' is given twice" +
                     (section.empty() ? "" : " in section '" + section + "'") + ": keep one");
    }
  }
}

}  // namespace

void OptionRegistry::ApplyYamlFile(const std::string& path, const std::string& stage) {
  const YAML::Node root = LoadConfig(path);
  if (root.IsNull()) return;  // an empty config changes nothing
  if (!root.IsMap()) {
    throw BadInput(path + ": a config file must be a mapping of option names to values");
  }
  std::optional<YAML::Node> own;  // the section of `stage`, applied over the top level
  Origins origins;
  CheckNoKeyTwice(root, path, "");
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (!IsSection(key, item.second, stage, Find(key))) {
      ApplyKey(*this, path, "", key, item.second, origins);
      continue;
    }
    if (!item.second.IsMap() && !item.second.IsNull()) {  // a null section is an empty one
      throw BadInput(path + ": unknown key '" + key + "': it is not an option of this tool, "
                     "and as the section of stage " + key +
                     " it must be a mapping of option names to values");
    }
    if (key == stage) own = item.second;
  }
  if (own && own->IsMap()) {
    CheckNoKeyTwice(*own, path, stage);
    for (const auto& item : *own) {
      ApplyKey(*this, path, stage, item.first.as<std::string>(), item.second, origins);
    }
  }
  for (const OptionSpec& spec : Options()) {
    const auto origin = origins.find(&spec);
    if (origin == origins.end()) continue;
    const std::string problem = ValueProblem(spec);
    if (!problem.empty()) throw BadInput(origin->second + " " + problem);
  }
}

}  // namespace benthic
