#include "benthic/init/pairing.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "benthic/core/error.h"

namespace benthic {
namespace {

std::regex Compile(const std::string& pattern) {
  std::regex re;
  try {
    re = std::regex(pattern);
  } catch (const std::regex_error& e) {
    throw BadInput("--pair-regex '" + pattern + "' is not a valid regular expression: " + e.what());
  }
  if (re.mark_count() < 1) {
    throw BadInput("--pair-regex '" + pattern +
                   "' has no capture group; group 1 must capture the pairing key, e.g. (\\d+)");
  }
  return re;
}

std::string Normalise(std::string key) {
  if (!key.empty() && std::all_of(key.begin(), key.end(), ::isdigit)) {
    const auto first = key.find_first_not_of('0');
    key = first == std::string::npos ? "0" : key.substr(first);
  }
  return key;
}

std::string KeyOf(const std::string& path, const std::regex& re) {
  const std::string name = std::filesystem::path(path).filename().string();
  std::smatch m;
  if (!std::regex_search(name, m, re) || !m[1].matched) return "";
  return Normalise(m[1].str());
}

// Numbers by value, then text.
struct KeyLess {
  bool operator()(const std::string& a, const std::string& b) const {
    const bool na = !a.empty() && std::all_of(a.begin(), a.end(), ::isdigit);
    const bool nb = !b.empty() && std::all_of(b.begin(), b.end(), ::isdigit);
    if (na && nb && a.size() != b.size()) return a.size() < b.size();
    if (na != nb) return na;
    return a < b;
  }
};

using KeyMap = std::map<std::string, std::string, KeyLess>;

KeyMap Index(const std::vector<std::string>& paths, const std::regex& re,
             std::vector<std::string>* unkeyed, const std::string& side) {
  KeyMap map;
  for (const auto& p : paths) {
    const std::string key = KeyOf(p, re);
    if (key.empty()) {
      unkeyed->push_back(p);
      continue;
    }
    const auto [it, inserted] = map.emplace(key, p);
    if (!inserted) {
      throw BadInput(side + " images " + it->second + " and " + p + " have the same pairing key '" +
                     key + "'; set --pair-regex so that each image's key is unique");
    }
  }
  return map;
}

}  // namespace

std::string PairKey(const std::string& path, const std::string& pair_regex) {
  return KeyOf(path, Compile(pair_regex));
}

Pairing PairImages(const std::vector<std::string>& left, const std::vector<std::string>& right,
                   const std::string& pair_regex) {
  const std::regex re = Compile(pair_regex);
  for (const auto& path : left) {
    if (std::find(right.begin(), right.end(), path) != right.end()) {
      throw BadInput("--left and --right both take " + path +
                     ": give each camera's images, e.g. two folders or two globs");
    }
  }
  Pairing out;
  const KeyMap l = Index(left, re, &out.unpaired, "left");
  const KeyMap r = Index(right, re, &out.unpaired, "right");
  for (const auto& [key, path] : l) {
    const auto it = r.find(key);
    if (it == r.end()) {
      out.unpaired.push_back(path);
    } else {
      out.pairs.push_back({key, path, it->second});
    }
  }
  for (const auto& [key, path] : r) {
    if (l.find(key) == l.end()) out.unpaired.push_back(path);
  }
  std::sort(out.unpaired.begin(), out.unpaired.end());
  return out;
}

}  // namespace benthic
