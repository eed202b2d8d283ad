// Section "survey": frames, images, cameras, the rig, the water (report/report.h).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "benthic/core/error.h"
#include "benthic/model/colmap_model.h"
#include "benthic/report/html.h"
#include "sections.h"

namespace benthic::report_detail {
namespace {
namespace fs = std::filesystem;

std::string Distortion(const CameraRow& camera) {
  static const char* kNames[] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
  std::string text;
  for (std::size_t i = 4; i < camera.params.size() && i - 4 < std::size(kNames); ++i) {
    text += (text.empty() ? "" : ", ") + std::string(kNames[i - 4]) + " " + Num(camera.params[i], 5);
  }
  return text.empty() ? "none" : text;
}

std::string CamerasTable(const ReportInputs& in) {
  std::map<CameraId, std::string> roles;
  for (const RigCameraRow& r : in.db.Db().ReadRigCameras()) roles[r.camera_id] = r.role;
  std::vector<std::vector<std::string>> rows;
  for (const CameraRow& c : in.db.Db().ReadCameras()) {
    const bool has_focal = c.params.size() >= 4;
    rows.push_back({std::to_string(c.camera_id.value), roles.count(c.camera_id) ? roles[c.camera_id] : "",
                    ColmapCameraModelName(c.model_id),
                    std::to_string(c.width) + " x " + std::to_string(c.height),
                    has_focal ? Num(c.params[0], 7) + ", " + Num(c.params[1], 7) : "",
                    has_focal ? Num(c.params[2], 7) + ", " + Num(c.params[3], 7) : "",
                    Distortion(c)});
  }
  return Table({"camera", "role", "model", "size [px]", "focal length fx, fy [px]",
                "principal point cx, cy [px]", "distortion"}, rows);
}

// The rig's baseline as calibrated (database) and as the sparse model holds it (rig.txt).
std::string RigLines(const ReportInputs& in) {
  std::string html;
  for (const RigRow& rig : in.db.Db().ReadRigs()) {
    html += "<li>rig " + Escape(rig.name) + ": calibrated baseline " + Num(rig.baseline_m, 6) +
            " m</li>\n";
  }
  if (in.model && !in.model->rigs.empty()) {
    for (const auto& [id, rig] : in.model->rigs) {
      html += "<li>sparse model (sparse/rig.txt), rig " + std::to_string(id.value) +
              ": baseline " + Num(rig.right_from_left.translation.norm(), 6) + " m</li>\n";
    }
  } else if (!in.db.Db().ReadRigs().empty()) {
    html += "<li>sparse model's rig: not available: " +
            Escape(in.model ? "the model has no rig.txt (a mono model)" : in.model_problem) +
            "</li>\n";
  }
  return html;
}

// The water of a benthic-synth survey (its scene.yaml in the image root), else "not recorded".
std::string Water(const ReportInputs& in) {
  std::string root;
  try {
    root = in.db.ImageRoot();
  } catch (const BadInput&) {
    return "not recorded (the project has no image root)";
  }
  const fs::path scene = fs::path(root) / "scene.yaml";
  if (!fs::is_regular_file(scene)) return "not recorded";
  try {
    const YAML::Node node = YAML::LoadFile(scene.string());
    if (node["format"].as<std::string>("") != "benthic-synth-scene") return "not recorded";
    std::string text = node["water"]["name"].as<std::string>("unnamed") +
                       " (a benthic-synth survey: " + scene.string();
    if (const YAML::Node a = node["water"]["attenuation_per_m"]; a.IsSequence() && a.size() == 3) {
      text += "; attenuation R G B " + Num(a[0].as<double>(), 3) + ", " + Num(a[1].as<double>(), 3) +
              ", " + Num(a[2].as<double>(), 3) + " per m";
    }
    return text + ")";
  } catch (const YAML::Exception& e) {
    return "not recorded (" + scene.string() + " could not be read: " + e.what() + ")";
  }
}

std::string Registration(const ReportInputs& in) {
  std::ifstream file(in.Path("sparse/statistics.json"));
  const nlohmann::json stats = nlohmann::json::parse(file, nullptr, false);
  if (!stats.is_object()) return "not available: " + in.model_problem;
  return std::to_string(stats.value("frames", 0)) + " frames of " +
         std::to_string(stats.value("input_frames", 0)) + ", " +
         std::to_string(stats.value("images", 0)) + " images registered (sparse/statistics.json)";
}

}  // namespace

std::string SurveySection(const ReportInputs& in) {
  const Database& db = in.db.Db();
  std::string html = "<ul>\n<li>mode: " + Escape(in.db.Mode()) + "</li>\n<li>frames: " +
                     std::to_string(db.CountRows("frames")) + ", images: " +
                     std::to_string(db.CountRows("images")) + "</li>\n<li>registered: " +
                     Escape(Registration(in)) + "</li>\n";
  try {
    html += "<li>image root: " + Escape(in.db.ImageRoot()) + "</li>\n";
  } catch (const BadInput&) {
  }
  html += RigLines(in) + "<li>water: " + Escape(Water(in)) + "</li>\n</ul>\n";
  return html + CamerasTable(in);
}

}  // namespace benthic::report_detail
