#include "benthic/core/options.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "benthic/core/error.h"
#include "overloaded.h"

namespace benthic {
namespace {

// The shortest text that reads back as `v`: 1, 0.5, 1e-05, nan.
std::string NumberText(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}

bool IsInteger(const OptionTarget& target) { return std::holds_alternative<int*>(target); }

// Sets one end of the bounds of `spec`; an open end of an int option becomes a closed one.
OptionSpec& SetBound(OptionSpec& spec, bool is_low, double value, bool open) {
  Ensure(IsInteger(spec.target) || std::holds_alternative<double*>(spec.target),
         "option --" + spec.name + ": a range on an option that is not a number");
  if (IsInteger(spec.target) && open) {
    value = is_low ? std::floor(value) + 1 : std::ceil(value) - 1;
    open = false;
  }
  (is_low ? spec.bounds.low : spec.bounds.high) = value;
  (is_low ? spec.bounds.low_open : spec.bounds.high_open) = open;
  return spec;
}

bool InBounds(const OptionBounds& b, double v) {
  if (!std::isfinite(v)) return false;
  if (b.low && (b.low_open ? !(v > *b.low) : !(v >= *b.low))) return false;
  if (b.high && (b.high_open ? !(v < *b.high) : !(v <= *b.high))) return false;
  return true;
}

std::string BoundsText(const OptionBounds& b, bool integer) {
  if (b.low && b.high) {
    if (integer) return "from " + NumberText(*b.low) + " to " + NumberText(*b.high);
    return std::string("in ") + (b.low_open ? "(" : "[") + NumberText(*b.low) + ", " +
           NumberText(*b.high) + (b.high_open ? ")" : "]");
  }
  if (b.low) return (b.low_open ? "above " : "at least ") + NumberText(*b.low);
  if (b.high) return (b.high_open ? "below " : "at most ") + NumberText(*b.high);
  return "";
}

}  // namespace

OptionSpec& OptionSpec::AtLeast(double low) { return SetBound(*this, true, low, false); }
OptionSpec& OptionSpec::Above(double low) { return SetBound(*this, true, low, true); }
OptionSpec& OptionSpec::AtMost(double high) { return SetBound(*this, false, high, false); }
OptionSpec& OptionSpec::Below(double high) { return SetBound(*this, false, high, true); }
OptionSpec& OptionSpec::Range(double low, double high) { return AtLeast(low).AtMost(high); }

std::string AllowedText(const OptionSpec& spec) {
  if (!spec.choices.empty()) return "one of " + JoinChoices(spec.choices);
  return BoundsText(spec.bounds, IsInteger(spec.target));
}

std::string ValueProblem(const OptionSpec& spec) {
  if (!spec.choices.empty()) {
    const std::string& value = *std::get<std::string*>(spec.target);
    if (std::find(spec.choices.begin(), spec.choices.end(), value) != spec.choices.end()) {
      return "";
    }
    return "must be " + AllowedText(spec) + ", got '" + value + "'";
  }
  if (!spec.bounds.Any()) return "";
  if (const int* v = IsInteger(spec.target) ? std::get<int*>(spec.target) : nullptr) {
    if (InBounds(spec.bounds, *v)) return "";
    return "must be " + AllowedText(spec) + ", got " + std::to_string(*v);
  }
  const double v = *std::get<double*>(spec.target);
  if (InBounds(spec.bounds, v)) return "";
  return std::string("must be ") + (std::isfinite(v) ? "" : "a finite number ") + AllowedText(spec) +
         ", got " + NumberText(v);
}

const std::vector<std::string>& ConfigSectionNames() {
  static const std::vector<std::string> names = {
      "init", "colour", "features", "match", "sfm",  "mvs",        "mesh",
      "texture", "eval", "eval-table", "synth", "run", "report"};
  return names;
}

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

void OptionRegistry::CheckValues() const {
  for (const auto& spec : options_) {
    const std::string problem = ValueProblem(spec);
    if (!problem.empty()) throw BadInput("--" + spec.name + " " + problem);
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
                                   out += (i ? ", " : "") +
                                          nlohmann::json((*v)[i]).dump(
                                              -1, ' ', false,
                                              nlohmann::json::error_handler_t::replace);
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
    const std::string allowed = AllowedText(spec);
    out << YAML::Comment(allowed.empty() ? spec.help : spec.help + "; must be " + allowed);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string OptionRegistry::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& spec : options_) {
    if (spec.config_key) j[spec.name] = std::visit([](auto* v) { return nlohmann::json(*v); },
                                                   spec.target);
  }
  // A path or label with a byte that is not UTF-8 is kept, written as U+FFFD.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace benthic
