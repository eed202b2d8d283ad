#include "benthic/sfm/model_statistics.h"

#include <nlohmann/json.hpp>

#include "benthic/sfm/import_model.h"

namespace benthic {

ModelStatistics ComputeStatistics(const Reconstruction& model,
                                  const std::map<RigId, double>& calibrated_baselines) {
  ModelStatistics s;
  s.images = static_cast<int>(model.images.size());
  s.frames = static_cast<int>(model.frames.size());
  s.points = static_cast<long long>(model.points.size());
  double error = 0;
  for (const auto& [id, point] : model.points) {
    for (const TrackElement& e : point.track) {
      const ModelImage& image = model.images.at(e.image_id);
      const Eigen::Vector3d in_camera = image.cam_from_world * point.xyz;
      const Eigen::Vector2d uv = ImageFromCamera(model.cameras.at(image.camera_id), in_camera);
      error += (uv - image.points2d.at(e.point2d_idx)).norm();
      ++s.observations;
    }
  }
  if (s.points > 0) s.mean_track_length = static_cast<double>(s.observations) / s.points;
  if (s.observations > 0) s.mean_reprojection_px = error / s.observations;
  double rig = 0, calibrated = 0;
  for (const auto& [id, frame] : model.frames) {
    const double in_model = model.rigs.at(frame.rig_id).right_from_left.translation.norm();
    const auto given = calibrated_baselines.find(frame.rig_id);
    rig += in_model;
    calibrated += given != calibrated_baselines.end() ? given->second : in_model;
  }
  if (s.frames > 0) {
    s.mean_baseline_m = MeanFrameBaseline(model);
    s.rig_baseline_m = rig / s.frames;
    s.calibrated_baseline_m = calibrated / s.frames;
  }
  return s;
}

std::string StatisticsJson(const ModelStatistics& s) {
  nlohmann::json j;
  j["format"] = "benthic-sfm-statistics";
  j["version"] = 1;
  j["images"] = s.images;
  j["frames"] = s.frames;
  j["points"] = s.points;
  j["observations"] = s.observations;
  j["mean_track_length"] = s.mean_track_length;
  j["mean_reprojection_px"] = s.mean_reprojection_px;
  if (s.frames > 0) {
    j["mean_baseline_m"] = s.mean_baseline_m;
    j["rig_baseline_m"] = s.rig_baseline_m;
    j["calibrated_baseline_m"] = s.calibrated_baseline_m;
  }
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace benthic
