// The scale-bars file of benthic-sfm --scale-bars (sfm/scale_bars.h): read and checked.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/sfm/scale_bars.h"

namespace benthic {
namespace {

constexpr int kScaleBarsVersion = 1;

YAML::Node Load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw BadInput(path + ": no such scale-bars file (--scale-bars)");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw BadInput(path + ": cannot read the scale-bars file (--scale-bars)");
  } catch (const YAML::Exception& e) {
    throw BadInput(path + ": not valid YAML: " + e.what());
  }
}

// The file's path and, once inside a bar, the bar: the prefix of every message.
struct Where {
  std::string path;
  std::string bar;
  std::string Say(const std::string& what) const {
    return path + (bar.empty() ? "" : ": bar " + bar) + ": " + what;
  }
};

double Number(const YAML::Node& node, const std::string& key, const Where& where) {
  try {
    return node[key].as<double>();
  } catch (const YAML::Exception&) {
    throw BadInput(where.Say("'" + key + "' is not a number"));
  }
}

void CheckHeader(const YAML::Node& root, const Where& where) {
  if (!root.IsMap() || !root["format"] || root["format"].as<std::string>("") != "benthic-scale-bars") {
    throw BadInput(where.Say("not a scale-bars file: its first key must be 'format: "
                             "benthic-scale-bars' (docs/sfm.md)"));
  }
  int version = 0;
  try {
    version = root["version"].as<int>();
  } catch (const YAML::Exception&) {
    throw BadInput(where.Say("'version' is missing or not a whole number"));
  }
  if (version < 1 || version > kScaleBarsVersion) {
    throw BadInput(where.Say("version " + std::to_string(version) + " is not one this benthic "
                             "reads (1): " + (version > 1 ? "a newer benthic wrote it" : "fix it")));
  }
}

std::vector<ScaleBarObservation> ReadEnd(const YAML::Node& bar, const std::string& key,
                                         const std::set<std::string>& image_names,
                                         const Where& where) {
  const YAML::Node list = bar[key];
  if (!list || !list.IsSequence()) {
    throw BadInput(where.Say("end '" + key + "' is missing: a list of {image, x, y}"));
  }
  std::vector<ScaleBarObservation> out;
  std::set<std::string> seen;
  for (const YAML::Node& o : list) {
    if (!o.IsMap() || !o["image"]) {
      throw BadInput(where.Say("end '" + key + "': each observation is {image: NAME, x: X, y: Y}"));
    }
    ScaleBarObservation observation;
    observation.image = o["image"].as<std::string>("");
    const Where at{where.path, where.bar + ", end " + key + ", image " + observation.image};
    observation.pixel = {Number(o, "x", at), Number(o, "y", at)};
    if (!observation.pixel.allFinite()) throw BadInput(at.Say("x, y must be finite numbers"));
    if (!image_names.contains(observation.image)) {
      throw BadInput(at.Say("no image of that name in the project (names are relative to the "
                            "image root, as benthic-init lists them: e.g. left/0003.png)"));
    }
    if (!seen.insert(observation.image).second) throw BadInput(at.Say("listed twice"));
    out.push_back(observation);
  }
  if (out.size() < 2) {
    throw BadInput(where.Say("end '" + key + "' is seen in " + std::to_string(out.size()) +
                             " image(s): an end needs at least two to be triangulated"));
  }
  return out;
}

ScaleBar ReadBar(const YAML::Node& node, std::size_t index, const std::set<std::string>& image_names,
                 const std::string& path) {
  ScaleBar bar;
  bar.id = node.IsMap() && node["id"] ? node["id"].as<std::string>("") : std::to_string(index + 1);
  const Where where{path, bar.id.empty() ? std::to_string(index + 1) : bar.id};
  if (!node.IsMap()) throw BadInput(where.Say("a bar is a mapping: id, length_m, a, b"));
  if (!node["length_m"]) throw BadInput(where.Say("'length_m' is missing"));
  bar.length_m = Number(node, "length_m", where);
  if (!(std::isfinite(bar.length_m) && bar.length_m > 0)) {
    throw BadInput(where.Say("length_m must be a positive number of metres"));
  }
  if (node["sigma_m"]) {
    bar.sigma_m = Number(node, "sigma_m", where);
    if (!(std::isfinite(bar.sigma_m) && bar.sigma_m >= 0)) {
      throw BadInput(where.Say("sigma_m must be a number of metres, 0 or more"));
    }
  }
  bar.ends = {ReadEnd(node, "a", image_names, where), ReadEnd(node, "b", image_names, where)};
  return bar;
}

}  // namespace

ScaleBars ReadScaleBars(const std::string& path, const std::set<std::string>& image_names) {
  const YAML::Node root = Load(path);
  const Where where{path, ""};
  CheckHeader(root, where);
  ScaleBars out;
  out.path = path;
  if (root["sigma_px"]) {
    out.sigma_px = Number(root, "sigma_px", where);
    if (!(std::isfinite(out.sigma_px) && out.sigma_px > 0)) {
      throw BadInput(where.Say("sigma_px must be a positive number of pixels"));
    }
  }
  const YAML::Node bars = root["bars"];
  if (!bars || !bars.IsSequence() || bars.size() == 0) {
    throw BadInput(where.Say("'bars' is missing or empty: a list of bars"));
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    out.bars.push_back(ReadBar(bars[i], i, image_names, path));
    if (!ids.insert(out.bars.back().id).second) {
      throw BadInput(where.Say("bar id '" + out.bars.back().id + "' is used twice"));
    }
  }
  return out;
}

}  // namespace benthic
