// The study file and benthic-run study's options (study/study.h).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "benthic/core/error.h"
#include "benthic/run/yaml_file.h"
#include "benthic/study/study.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;

using yaml_file::At;
using yaml_file::Resolve;
using yaml_file::Scalar;

template <typename T>
T Number(const std::string& path, const YAML::Node& key, const YAML::Node& value) {
  const std::string text = Scalar(path, key, value);
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    throw BadInput(At(path, value) + ": '" + key.as<std::string>() + "' must be a number, not '" +
                   text + "'");
  }
}

void OneOf(const std::string& path, const YAML::Node& node, const std::string& key,
           const std::string& value, const std::vector<std::string>& choices) {
  for (const std::string& c : choices) {
    if (c == value) return;
  }
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw BadInput(At(path, node) + ": '" + key + "' is '" + value + "'; it must be one of " + list);
}

StudySurvey ReadSurvey(const std::string& path, const YAML::Node& node) {
  if (!node.IsMap()) throw BadInput(At(path, node) + ": a survey must be a mapping of keys");
  StudySurvey s;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (key == "synth") {
      if (!item.second.IsMap() || item.second.size() == 0) {
        throw BadInput(At(path, item.second) + ": 'synth' must be a mapping of benthic-synth's "
                       "options (scene, rig, water, seed, ...)");
      }
      for (const auto& option : item.second) {
        const std::string name = option.first.as<std::string>();
        if (name == "out" || name == "scale" || name == "frames") {
          throw BadInput(At(path, option.first) + ": 'synth' cannot set '" + name + "': the "
                         "study sets it (the study's scale and frames, or --scale and --frames)");
        }
        s.synth.emplace_back(name, Scalar(path, option.first, option.second));
      }
      continue;
    }
    const std::string value = Scalar(path, item.first, item.second);
    if (key == "name") s.name = value;
    else if (key == "left") s.left = Resolve(path, value);
    else if (key == "right") s.right = Resolve(path, value);
    else if (key == "calibration") s.calibration = Resolve(path, value);
    else if (key == "true-calibration") s.true_calibration = Resolve(path, value);
    else if (key == "gt") s.gt = Resolve(path, value);
    else if (key == "scale-bars") s.scale_bars = Resolve(path, value);
    else {
      throw BadInput(At(path, item.first) + ": unknown key '" + key + "' in a survey (name, "
                     "synth, left, right, calibration, true-calibration, gt, scale-bars)");
    }
  }
  if (s.name.empty()) throw BadInput(At(path, node) + ": a survey needs a 'name'");
  const bool own = !s.left.empty() || !s.right.empty() || !s.gt.empty() ||
                   !s.scale_bars.empty() || !s.calibration.empty() || !s.true_calibration.empty();
  if (s.IsSynthetic() && own) {
    throw BadInput(At(path, node) + ": survey " + s.name + " is both benthic-synth's ('synth') "
                   "and the user's own (left, right, calibration, gt, ...): give one or the other");
  }
  if (!s.IsSynthetic() && (s.left.empty() || s.gt.empty() || s.calibration.empty())) {
    throw BadInput(At(path, node) + ": survey " + s.name + " needs 'synth' (benthic-synth's "
                   "options), or 'left' (and 'right' for stereo systems), 'calibration' and "
                   "'gt' (the ground-truth mesh)");
  }
  for (const std::string* file : {&s.left, &s.right, &s.calibration, &s.true_calibration, &s.gt,
                                   &s.scale_bars}) {
    if (!file->empty() && !fs::exists(*file)) {
      throw BadInput(At(path, node) + ": survey " + s.name + ": " + *file + " does not exist");
    }
  }
  return s;
}

StudySystem ReadSystem(const std::string& path, const YAML::Node& node) {
  if (!node.IsMap()) throw BadInput(At(path, node) + ": a system must be a mapping of keys");
  StudySystem s;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const std::string value = Scalar(path, item.first, item.second);
    if (key == "name") s.name = value;
    else if (key == "peer") OneOf(path, item.second, key, s.peer = value, {"colmap", "openmvs"});
    else if (key == "pipeline") s.pipeline = Resolve(path, value);
    else if (key == "images") OneOf(path, item.second, key, s.images = value, {"stereo", "left"});
    else if (key == "calibration") {
      OneOf(path, item.second, key, s.calibration = value, {"given", "true"});
    } else if (key == "scale") {
      OneOf(path, item.second, key, s.scale = value, {"fixed", "free"});
    } else if (key == "scale-bars") {
      OneOf(path, item.second, key, value, {"true", "false"});
      s.scale_bars = value == "true";
    } else {
      throw BadInput(At(path, item.first) + ": unknown key '" + key + "' in a system (name, "
                     "peer, pipeline, images, calibration, scale, scale-bars)");
    }
  }
  if (s.name.empty()) throw BadInput(At(path, node) + ": a system needs a 'name'");
  if (!s.pipeline.empty() && !fs::is_regular_file(s.pipeline)) {
    throw BadInput(At(path, node) + ": system " + s.name + ": its pipeline " + s.pipeline +
                   " does not exist");
  }
  if (!s.peer.empty()) s.images = "left";  // the peers reconstruct the left camera's images
  if (!s.peer.empty() && s.scale_bars) {
    throw BadInput(At(path, node) + ": system " + s.name + ": 'scale-bars' is for benthic's "
                   "systems (benthic-sfm --scale-bars), not a peer's");
  }
  return s;
}

StudyEvaluation ReadEvaluation(const std::string& path, const YAML::Node& node) {
  if (!node.IsMap()) throw BadInput(At(path, node) + ": 'evaluation' must be a mapping of keys");
  StudyEvaluation e;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (key == "until") {
      OneOf(path, item.second, key, e.until = Scalar(path, item.first, item.second),
            {"mesh", "texture"});
    } else if (key == "crop") {
      OneOf(path, item.second, key, e.crop = Scalar(path, item.first, item.second),
            {"gt-bbox", "none"});
    } else if (key == "clip") {
      e.clip = Number<double>(path, item.first, item.second);
      if (!(e.clip > 0)) throw BadInput(At(path, item.second) + ": 'clip' must be above 0");
    } else if (key == "bins") {
      e.bins = Number<int>(path, item.first, item.second);
      if (e.bins < 1 || e.bins > 1000) {
        throw BadInput(At(path, item.second) + ": 'bins' must be from 1 to 1000");
      }
    } else if (key == "thresholds") {
      e.thresholds = Scalar(path, item.first, item.second);
    } else {
      throw BadInput(At(path, item.first) + ": unknown key '" + key + "' in 'evaluation' "
                     "(until, crop, clip, bins, thresholds)");
    }
  }
  return e;
}

template <typename T>
void CheckNames(const std::string& path, const std::vector<T>& items, const char* what) {
  std::set<std::string> names;
  for (const T& item : items) {
    if (!names.insert(item.name).second) {
      throw BadInput(path + ": two " + what + " are named '" + item.name + "'");
    }
  }
}

template <typename T, typename Read>
std::vector<T> ReadList(const std::string& path, const YAML::Node& node, const char* key,
                        Read read) {
  if (!node.IsSequence()) throw BadInput(At(path, node) + ": '" + key + "' must be a list");
  std::vector<T> items;
  for (const auto& item : node) items.push_back(read(path, item));
  return items;
}

void ReadTopLevel(const std::string& path, const YAML::Node& root, Study& study) {
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (key == "out") {
      study.out = Scalar(path, item.first, item.second);
    } else if (key == "scale") {
      study.scale = Number<double>(path, item.first, item.second);
    } else if (key == "frames") {
      study.frames = Number<int>(path, item.first, item.second);
    } else if (key == "surveys") {
      study.surveys = ReadList<StudySurvey>(path, item.second, "surveys", ReadSurvey);
    } else if (key == "systems") {
      study.systems = ReadList<StudySystem>(path, item.second, "systems", ReadSystem);
    } else if (key == "evaluation") {
      study.evaluation = ReadEvaluation(path, item.second);
    } else {
      throw BadInput(At(path, item.first) + ": unknown key '" + key + "' (out, scale, frames, "
                     "surveys, systems, evaluation)");
    }
  }
}

}  // namespace

std::string StudySystem::EvalScale() const {
  if (!scale.empty()) return scale;
  return images == "stereo" ? "fixed" : "free";
}

void StudyOptions::Register(OptionRegistry& r) {
  r.Add("file", &file, "the study file: surveys, systems, evaluation (docs/study.md)")
      .positional = true;
  r.Add("scale", &scale, "benthic-synth's image size factor for every synthetic survey, "
                         "instead of the file's (0.5: a study within the hour; 0.25: a first "
                         "look); 0: the file's")
      .Range(0, 4);
  r.Add("frames", &frames, "stereo pairs of every synthetic survey, instead of the file's; 0: "
                           "benthic-synth's default for the scale; -1: the file's")
      .AtLeast(-1);
  r.Add("out", &out, "the study's folder, instead of the file's 'out'");
}

void StudyOptions::Check() const {
  if (file.size() != 1) {
    throw BadInput("benthic-run study takes one study file (got " + std::to_string(file.size()) +
                   ")");
  }
}

Study ReadStudy(const std::string& path, const StudyOptions& overrides) {
  const YAML::Node root = yaml_file::Load(path, "the study file");
  if (!root.IsMap()) {
    throw BadInput(path + ": a study file must be a mapping with 'surveys' and 'systems'");
  }
  Study study;
  study.path = path;
  ReadTopLevel(path, root, study);
  if (study.surveys.empty()) throw BadInput(path + ": the study has no surveys");
  if (study.systems.empty()) throw BadInput(path + ": the study has no systems");
  CheckNames(path, study.surveys, "surveys");
  CheckNames(path, study.systems, "systems");
  if (overrides.scale > 0) study.scale = overrides.scale;
  if (overrides.frames >= 0) study.frames = overrides.frames;
  if (!overrides.out.empty()) study.out = overrides.out;
  if (study.out.empty()) study.out = "study";
  if (!(study.scale > 0 && study.scale <= 4)) {
    throw BadInput(path + ": 'scale' must be in (0, 4]");
  }
  if (study.frames < 0) throw BadInput(path + ": 'frames' must be at least 0");
  return study;
}

std::string Slug(const std::string& name) {
  std::string slug;
  for (const char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0;
    if (keep) slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!slug.empty() && slug.back() != '-') slug += '-';
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return slug.empty() ? "row" : slug;
}

}  // namespace benthic
