// metrics.json: every figure of one run (format benthic-eval-metrics, version 1).
#include <nlohmann/json.hpp>

#include "benthic/core/version.h"
#include "benthic/eval/colour_map.h"
#include "benthic/eval/report.h"

namespace benthic {
namespace {

using nlohmann::json;

json StatsJson(const ErrorStats& s) {
  return {{"count", s.count}, {"mean", s.mean},     {"std", s.std}, {"rms", s.rms},
          {"median", s.median}, {"p90", s.p90},     {"p95", s.p95}, {"p99", s.p99},
          {"max", s.max}};
}

json MatrixJson(const Eigen::Matrix4d& m) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

json SimJson(const Sim3d& s) {
  return {{"matrix", MatrixJson(s.Matrix())},
          {"scale", s.scale},
          {"rotation_deg", s.RotationDegrees()},
          {"translation", {s.translation.x(), s.translation.y(), s.translation.z()}}};
}

json AlignmentJson(const EvalResult& r) {
  json a = {{"init", r.init},
            {"scale_mode", r.scale_mode},
            {"coarse_gt_from_model", SimJson(r.coarse_gt_from_model)},
            {"gt_from_model", SimJson(r.gt_from_model)}};
  if (r.icp) {
    a["icp"] = {{"iterations", r.icp->iterations},
                {"converged", r.icp->converged},
                {"correspondences", r.icp->correspondences},
                {"rms_point_to_plane", r.icp->rms_residual}};
  }
  if (r.global) {
    a["global"] = {{"voxel", r.global->voxel},
                   {"fitness", r.global->fitness},
                   {"inlier_rmse", r.global->inlier_rmse}};
  }
  return a;
}

json ScoresJson(const std::vector<ThresholdScore>& scores) {
  json out = json::array();
  for (const auto& s : scores) {
    out.push_back({{"threshold_m", s.threshold},
                   {"accuracy", s.accuracy},
                   {"completeness", s.completeness},
                   {"f_score", s.f_score}});
  }
  return out;
}

json VisibleJson(const VisibleGtResult& v) {
  const double share =
      v.samples ? static_cast<double>(v.kept) / static_cast<double>(v.samples) : 0.0;
  return {{"poses", v.poses_path},
          {"rig", v.rig_path},
          {"cameras", v.cameras},
          {"min_cameras", v.min_cameras},
          {"gt_samples", v.samples},
          {"gt_samples_kept", v.kept},
          {"kept_share", share},
          {"gt_to_model", StatsJson(v.gt_to_model)},
          {"thresholds", ScoresJson(v.scores)}};
}

json LegendJson(double clip) {
  json stops = json::array();
  for (const LegendStop& s : ErrorLegend(clip)) {
    stops.push_back({{"error_m", s.value},
                     {"rgb", {std::lround(s.colour.x() * 255), std::lround(s.colour.y() * 255),
                              std::lround(s.colour.z() * 255)}}});
  }
  return {{"clip_m", clip},
          {"ramp", "blue-cyan-green-yellow-red, linear in error"},
          {"above_clip", "red"},
          {"cropped_out", "grey (128, 128, 128)"},
          {"stops", stops}};
}

}  // namespace

std::string MetricsJson(const EvalResult& r) {
  json j;
  j["format"] = "benthic-eval-metrics";
  j["version"] = 1;
  j["benthic_version"] = kVersion;
  j["label"] = r.label;
  j["model"] = {{"path", r.model_path}, {"kind", r.model_is_mesh ? "mesh" : "point cloud"}};
  j["gt"] = {{"path", r.gt_path}};
  j["options"] = json::parse(r.options_json.empty() ? "{}" : r.options_json);
  j["alignment"] = AlignmentJson(r);
  j["crop"] = {{"rule", r.crop}, {"model_samples_dropped", r.cropped_out}};
  j["model_to_gt"] = StatsJson(r.model_to_gt);
  j["gt_to_model"] = StatsJson(r.gt_to_model);
  j["hausdorff"] = {{"model_to_gt", r.model_to_gt.max},
                    {"gt_to_model", r.gt_to_model.max},
                    {"symmetric", r.hausdorff}};
  j["thresholds"] = ScoresJson(r.scores);
  j["gt_visible"] = r.gt_visible ? VisibleJson(*r.gt_visible) : json(nullptr);
  j["photometric"] = r.photometric ? StatsJson(*r.photometric) : json(nullptr);
  j["photometric_angle_deg"] = r.photometric_angle ? StatsJson(*r.photometric_angle) : json(nullptr);
  if (r.photometric_scaled) {
    j["photometric_scaled"] = StatsJson(*r.photometric_scaled);
    j["photometric_scaled"]["gain"] = r.photometric_gain;
  } else {
    j["photometric_scaled"] = nullptr;
  }
  if (r.poses) {
    j["poses"] = {{"cameras", r.poses->cameras},
                  {"similarity_scale", r.poses->similarity_scale},
                  {"position_m", {{"mean", r.poses->position_mean},
                                  {"median", r.poses->position_median},
                                  {"rmse", r.poses->position_rmse},
                                  {"max", r.poses->position_max}}},
                  {"rotation_deg", {{"mean", r.poses->rotation_mean},
                                    {"median", r.poses->rotation_median},
                                    {"max", r.poses->rotation_max}}}};
  } else {
    j["poses"] = nullptr;
  }
  j["legend"] = LegendJson(r.clip);
  j["histogram"] = {{"clip_m", r.clip},
                    {"bins", r.histogram.empty() ? 0 : r.histogram.size() - 1},
                    {"percent", r.histogram}};
  j["files"] = {"metrics.json", "table.md", "table.csv", "errors.ply", "histogram.svg",
                "heatmap.png"};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace benthic
