#pragma once
// Reading a user's YAML file (benthic-run's batch file, benthic-run study's study file): where a
// node is, paths relative to the file, single values. Every message names the file and line.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <string>

#include "benthic/core/error.h"

namespace benthic::yaml_file {

// "FILE:LINE" of `node` in the file `path`.
inline std::string At(const std::string& path, const YAML::Node& node) {
  return path + ":" + std::to_string(node.Mark().line + 1);
}

// BadInput naming the file and line for a key that is not a name (empty, a list or a mapping,
// which YAML allows after '?') or is given twice in one mapping: yaml-cpp keeps both and a
// lookup takes the first, so the file would mean two things. Checked at every depth.
inline void CheckKeys(const std::string& path, const YAML::Node& node) {
  if (node.IsSequence()) {
    for (const auto& item : node) CheckKeys(path, item);
  } else if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& item : node) {
      if (!item.first.IsScalar()) {
        throw BadInput(At(path, item.first) + ": a key that is not a name (empty, a list or a "
                       "mapping)");
      }
      const std::string key = item.first.as<std::string>();
      if (!seen.insert(key).second) {
        throw BadInput(At(path, item.first) + ": '" + key + "' is given twice here: keep one");
      }
      CheckKeys(path, item.second);
    }
  }
}

// The file's YAML; BadInput naming it when it cannot be read (`what`: "the batch file"), is not
// YAML, or has a key CheckKeys refuses.
inline YAML::Node Load(const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw BadInput(path + ": cannot read " + what + " (does it exist?)");
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": not valid YAML: " + e.what());
  }
  CheckKeys(path, root);
  return root;
}

// A path the file `file` gives, relative to the file's folder unless absolute.
inline std::string Resolve(const std::string& file, const std::string& value) {
  const std::filesystem::path p(value);
  return p.is_absolute() ? value
                         : (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

// The single value of `key`; BadInput naming the file and line when it is a list or a mapping.
inline std::string Scalar(const std::string& path, const YAML::Node& key, const YAML::Node& value) {
  if (!value.IsScalar()) {
    throw BadInput(At(path, value) + ": '" + key.as<std::string>() + "' must be a single value");
  }
  return value.as<std::string>();
}

}  // namespace benthic::yaml_file
