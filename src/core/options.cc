#include "benthic/core/options.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "benthic/core/error.h"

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

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}

// Sets the field behind `spec` from a YAML node; throws BadInput naming file and key.
void SetFromYaml(const OptionSpec& spec, const YAML::Node& node, const std::string& file) {
  const auto fail = [&] {
    std::ostringstream value;
    value << node;
    throw BadInput(file + ": key '" + spec.name + "' must be " + TypeName(spec.target) +
                   ", got '" + value.str() + "'");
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

nlohmann::json ToJsonValue(const OptionTarget& target) {
  return std::visit([](auto* v) { return nlohmann::json(*v); }, target);
}

}  // namespace

OptionSpec& OptionRegistry::Add(std::string name, OptionTarget target, std::string help) {
  Ensure(Find(name) == nullptr, "option registered twice: " + name);
  OptionSpec spec;
  spec.name = std::move(name);
  spec.help = std::move(help);
  spec.target = target;
  spec.group = group_;
  options_.push_back(std::move(spec));
  return options_.back();
}

OptionSpec& OptionRegistry::AddChoice(std::string name, std::string* target,
                                      std::vector<std::string> choices, std::string help) {
  OptionSpec& spec = Add(std::move(name), target, std::move(help));
  spec.choices = std::move(choices);
  return spec;
}

const OptionSpec* OptionRegistry::Find(const std::string& name) const {
  for (const auto& spec : options_) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

void OptionRegistry::ApplyYamlFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw BadInput(path + ": cannot read the config file (does it exist?)");
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) return;  // an empty config changes nothing
  if (!root.IsMap()) {
    throw BadInput(path + ": a config file must be a mapping of option names to values");
  }
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    const OptionSpec* spec = Find(key);
    if (spec == nullptr || !spec->config_key) {
      throw BadInput(path + ": unknown key '" + key +
                     "' (the keys are the long option names; see --help)");
    }
    if (spec->given_on_cli) continue;  // the command line wins
    SetFromYaml(*spec, item.second, path);
    if (!spec->choices.empty()) {
      const auto& value = *std::get<std::string*>(spec->target);
      bool ok = false;
      for (const auto& c : spec->choices) ok = ok || c == value;
      if (!ok) {
        throw BadInput(path + ": key '" + key + "' is " + Quote(value) + "; it must be one of " +
                       JoinChoices(spec->choices));
      }
    }
  }
}

void OptionRegistry::CheckChoices() const {
  for (const auto& spec : options_) {
    if (spec.choices.empty()) continue;
    const auto& value = *std::get<std::string*>(spec.target);
    bool ok = false;
    for (const auto& c : spec.choices) ok = ok || c == value;
    if (!ok) {
      throw BadInput("--" + spec.name + " is " + Quote(value) + "; it must be one of " +
                     JoinChoices(spec.choices));
    }
  }
}

std::string OptionValueText(const OptionTarget& target) {
  return std::visit(Overloaded{[](bool* v) { return std::string(*v ? "true" : "false"); },
                               [](int* v) { return std::to_string(*v); },
                               [](double* v) {
                                 std::ostringstream s;
                                 s << *v;
                                 return s.str();
                               },
                               [](std::string* v) { return *v; },
                               [](std::vector<std::string>* v) {
                                 std::string out = "[";
                                 for (size_t i = 0; i < v->size(); ++i) {
                                   out += (i ? ", " : "") + nlohmann::json((*v)[i]).dump();
                                 }
                                 return out + "]";
                               }},
                    target);
}

std::string OptionRegistry::ToYaml() const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& spec : options_) {
    if (!spec.config_key) continue;
    out << YAML::Key << spec.name << YAML::Value;
    std::visit(Overloaded{[&](bool* v) { out << *v; }, [&](int* v) { out << *v; },
                          [&](double* v) { out << *v; },
                          [&](std::string* v) { out << YAML::DoubleQuoted << *v; },
                          [&](std::vector<std::string>* v) {
                            out << YAML::Flow << YAML::BeginSeq;
                            for (const auto& s : *v) out << YAML::DoubleQuoted << s;
                            out << YAML::EndSeq;
                          }},
               spec.target);
    out << YAML::Comment(spec.help);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string OptionRegistry::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& spec : options_) {
    if (spec.config_key) j[spec.name] = ToJsonValue(spec.target);
  }
  return j.dump();
}

}  // namespace benthic
