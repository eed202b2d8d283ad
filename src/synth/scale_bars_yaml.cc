// The text of benthic-synth's two scale-bar files (synth/scale_bars.h, docs/synth-format.md):
// gt/scale_bars.yaml, the truth, and scale_bars.yaml, what benthic-sfm --scale-bars reads.
#include <yaml-cpp/yaml.h>

#include "benthic/synth/scale_bars.h"

namespace benthic {
namespace {

void EmitPoint(YAML::Emitter& y, const std::string& key, const Eigen::Vector3d& p) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << p.z()
    << YAML::EndSeq;
}

void BeginFile(YAML::Emitter& y, const std::string& format) {
  y.SetDoublePrecision(17);  // the numbers round-trip exactly
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << format;
  y << YAML::Key << "version" << YAML::Value << 1;
}

}  // namespace

std::string ScaleBarsTruthYaml(const std::vector<SynthScaleBar>& bars,
                               const ScaleBarObservations& observations) {
  YAML::Emitter y;
  BeginFile(y, "benthic-synth-scale-bars");
  y << YAML::Key << "bars" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < bars.size(); ++k) {
    const SynthScaleBar& bar = bars[k];
    y << YAML::BeginMap;
    y << YAML::Key << "id" << YAML::Value << bar.id;
    EmitPoint(y, "a", bar.ends[0]);
    EmitPoint(y, "b", bar.ends[1]);
    y << YAML::Key << "length_m" << YAML::Value << bar.length_m;
    y << YAML::Key << "width_m" << YAML::Value << bar.width_m;
    y << YAML::Key << "target_radius_m" << YAML::Value << bar.target_radius_m;
    y << YAML::Key << "images_a" << YAML::Value << observations[k][0].size();
    y << YAML::Key << "images_b" << YAML::Value << observations[k][1].size();
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string ScaleBarsUserYaml(const std::vector<SynthScaleBar>& bars,
                              const ScaleBarObservations& observations, double sigma_px) {
  YAML::Emitter y;
  BeginFile(y, "benthic-scale-bars");
  y << YAML::Key << "sigma_px" << YAML::Value << sigma_px;
  y << YAML::Key << "bars" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < bars.size(); ++k) {
    y << YAML::BeginMap;
    y << YAML::Key << "id" << YAML::Value << std::to_string(bars[k].id);
    y << YAML::Key << "length_m" << YAML::Value << bars[k].length_m;
    for (int e = 0; e < 2; ++e) {
      y << YAML::Key << (e == 0 ? "a" : "b") << YAML::Value << YAML::BeginSeq;
      for (const ScaleBarObservation& o : observations[k][e]) {
        y << YAML::Flow << YAML::BeginMap << YAML::Key << "image" << YAML::Value << o.image
          << YAML::Key << "x" << YAML::Value << o.pixel.x() << YAML::Key << "y" << YAML::Value
          << o.pixel.y() << YAML::EndMap;
      }
      y << YAML::EndSeq;
    }
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace benthic
