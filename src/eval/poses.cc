// Ground-truth poses, matching model images to frames, and camera-pose errors.
#include "benthic/eval/poses.h"

#include <algorithm>
#include <regex>

#include "benthic/core/logging.h"
#include "benthic/eval/statistics.h"
#include "benthic/model/poses_file.h"

namespace benthic {

std::map<int, Rigid3d> ReadGroundTruthPoses(const std::string& path) {
  const std::vector<Rigid3d> rig_from_world = ReadSynthPoses(path);
  std::map<int, Rigid3d> poses;
  for (std::size_t frame = 0; frame < rig_from_world.size(); ++frame) {
    poses.emplace(static_cast<int>(frame), rig_from_world[frame]);
  }
  return poses;
}

std::vector<PosePair> MatchPoses(const std::vector<NamedPose>& model,
                                 const std::map<int, Rigid3d>& gt,
                                 const std::optional<Rigid3d>& right_from_left) {
  static const std::regex kLastNumber(R"((\d+)\D*$)");
  const auto lower = [](std::string name) {
    std::transform(name.begin(), name.end(), name.begin(), ::tolower);
    return name;
  };
  // A model none of whose names says left or right is one camera's (a mono survey made from
  // the left images' folder): every image is then the left camera's.
  const bool one_camera = std::none_of(model.begin(), model.end(), [&](const NamedPose& p) {
    const std::string name = lower(p.name);
    return name.find("left") != std::string::npos || name.find("right") != std::string::npos;
  });
  if (one_camera && right_from_left && !model.empty()) {
    spdlog::warn("eval: no model image's name says left or right (e.g. {}): every one is taken "
                 "as the left camera's", model.front().name);
  }
  std::vector<PosePair> pairs;
  for (const NamedPose& pose : model) {
    const std::string name = lower(pose.name);
    const bool right = name.find("right") != std::string::npos;
    if (right ? !right_from_left : !one_camera && name.find("left") == std::string::npos) continue;
    std::smatch match;
    if (!std::regex_search(pose.name, match, kLastNumber)) continue;
    const auto it = gt.find(std::stoi(match[1]));
    if (it == gt.end()) continue;
    const Rigid3d truth = right ? *right_from_left * it->second : it->second;
    pairs.push_back({pose.name, it->first, pose.cam_from_world, truth});
  }
  return pairs;
}

Eigen::Vector3d CameraCentre(const Rigid3d& cam_from_world) {
  return cam_from_world.Inverse().translation;
}

PoseErrors ComparePoses(const std::vector<PosePair>& pairs, const Sim3d& gt_from_model) {
  std::vector<double> positions, rotations;
  for (const PosePair& p : pairs) {
    const Eigen::Vector3d centre = gt_from_model * CameraCentre(p.model_cam_from_world);
    positions.push_back((centre - CameraCentre(p.gt_cam_from_world)).norm());
    // The model camera's orientation in the gt frame: R_cam_from_model * R_gt_from_model^T.
    const Eigen::Matrix3d model_in_gt =
        p.model_cam_from_world.rotation.toRotationMatrix() * gt_from_model.rotation.transpose();
    const Eigen::Matrix3d difference =
        model_in_gt * p.gt_cam_from_world.rotation.toRotationMatrix().transpose();
    rotations.push_back(Eigen::AngleAxisd(difference).angle() * 180 / M_PI);
  }
  PoseErrors errors;
  errors.cameras = pairs.size();
  if (pairs.empty()) return errors;
  const ErrorStats position = Summarise(positions), rotation = Summarise(rotations);
  errors.position_mean = position.mean;
  errors.position_median = position.median;
  errors.position_max = position.max;
  errors.position_rmse = position.rms;
  errors.rotation_mean = rotation.mean;
  errors.rotation_median = rotation.median;
  errors.rotation_max = rotation.max;
  return errors;
}

}  // namespace benthic
