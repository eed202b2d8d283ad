// OptionRegistry::ApplyYamlFile: reading a config file into the registered options.
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "benthic/core/error.h"
#include "benthic/core/options.h"

namespace benthic {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

const char* TypeName(const OptionTarget& target) {
  return std::visit(Overloaded{[](bool*) { return "true or false"; },
                               [](int*) { return "an integer"; },
                               [](double*) { return "a number"; },
                               [](std::string*) { return "a string"; },
                               [](std::vector<std::string>*) { return "a list of strings"; }},
                    target);
}

// Sets the field behind `spec` from a YAML node; throws BadInput saying `where`.
void SetFromYaml(const OptionSpec& spec, const YAML::Node& node, const std::string& where) {
  const auto fail = [&] {
    std::ostringstream value;
    value << node;
    throw BadInput(where + " must be " + TypeName(spec.target) + ", got '" + value.str() + "'");
  };
  try {
    std::visit(Overloaded{[&](bool* v) { *v = node.as<bool>(); },
                          [&](int* v) { *v = node.as<int>(); },
                          [&](double* v) { *v = node.as<double>(); },
                          [&](std::string* v) {
                            if (!node.IsScalar()) fail();
                            *v = node.as<std::string>();
                          },
                          [&](std::vector<std::string>* v) {
                            if (node.IsScalar()) {
                              *v = {node.as<std::string>()};
                            } else {
                              *v = node.as<std::vector<std::string>>();
                            }
                          }},
               spec.target);
  } catch (const YAML::Exception&) {
    fail();
  }
}

YAML::Node LoadConfig(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw BadInput(path + ": cannot read the config file (does it exist?)");
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": not valid YAML: " + e.what());
  }
}

// Applies one key of the config file.
void ApplyKey(const OptionRegistry& registry, const std::string& path, const std::string& key,
              const YAML::Node& value) {
  const OptionSpec* spec = registry.Find(key);
  if (spec == nullptr || !spec->config_key) {
    throw BadInput(path + ": unknown key '" + key +
                   "' (the keys are the long option names; see --help)");
  }
  if (spec->given_on_cli) return;  // the command line wins
  const std::string where = path + ": key '" + key + "'";
  SetFromYaml(*spec, value, where);
  const std::string problem = ValueProblem(*spec);
  if (!problem.empty()) throw BadInput(where + " " + problem);
}

}  // namespace

void OptionRegistry::ApplyYamlFile(const std::string& path) {
  const YAML::Node root = LoadConfig(path);
  if (root.IsNull()) return;  // an empty config changes nothing
  if (!root.IsMap()) {
    throw BadInput(path + ": a config file must be a mapping of option names to values");
  }
  for (const auto& item : root) ApplyKey(*this, path, item.first.as<std::string>(), item.second);
}

}  // namespace benthic
