#pragma once
// Reading a user's YAML file (benthic-run's batch file, benthic-run study's study file): where a
// node is, paths relative to the file, single values. Every message names the file and line.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "benthic/core/error.h"

namespace benthic::yaml_file {

// The file's YAML; BadInput naming it when it cannot be read (`what`: "the batch file") or is
// not YAML.
inline YAML::Node Load(const std::string& path, const std::string& what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw BadInput(path + ": cannot read " + what + " (does it exist?)");
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": not valid YAML: " + e.what());
  }
}

// "FILE:LINE" of `node` in the file `path`.
inline std::string At(const std::string& path, const YAML::Node& node) {
  return path + ":" + std::to_string(node.Mark().line + 1);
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
