#include <ceres/ceres.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <random>

#include "map_steps.h"

namespace benthic {
namespace {

struct Correspondence {
  TrackElement element;
  Eigen::Vector3d xyz;
};

// The frame's keypoints whose tracks have a point, per sensor.
std::vector<std::vector<Correspondence>> Correspondences(const MapState& state, FrameId frame) {
  const SfmFrame& f = state.Input().frames.at(frame);
  std::vector<std::vector<Correspondence>> by_sensor(f.sensors.size());
  for (std::size_t s = 0; s < f.sensors.size(); ++s) {
    const ImageId image = f.sensors[s].image_id;
    const std::vector<int>& track_of = state.TrackSet().track_of.at(image);
    for (std::size_t k = 0; k < track_of.size(); ++k) {
      if (track_of[k] < 0 || !state.PointOf(track_of[k])) continue;
      by_sensor[s].push_back({{image, static_cast<std::uint32_t>(k)}, state.PointOf(track_of[k])->xyz});
    }
  }
  return by_sensor;
}

// RANSAC PnP on one sensor's correspondences, in normalised coordinates; the sensor's pose.
// OpenCV's RANSAC draws from a generator that always starts from the same state, so the seed
// acts through the order of the correspondences.
std::optional<Rigid3d> RansacPnp(const MapState& state, std::vector<Correspondence> c,
                                 const RegistrationOptions& o, std::uint64_t seed) {
  if (c.size() < 6) return std::nullopt;
  std::shuffle(c.begin(), c.end(), std::mt19937_64(seed));
  const Camera camera = state.CameraOf(c.front().element.image_id);
  std::vector<cv::Point3d> world;
  std::vector<cv::Point2d> rays;
  for (const Correspondence& x : c) {
    const Eigen::Vector3d ray = CameraRayFromImage(camera, state.Keypoint(x.element));
    world.emplace_back(x.xyz.x(), x.xyz.y(), x.xyz.z());
    rays.emplace_back(ray.x(), ray.y());
  }
  const double threshold = o.max_error_px / (0.5 * (camera.Fx() + camera.Fy()));
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  const bool ok = cv::solvePnPRansac(world, rays, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec,
                                     tvec, false, o.ransac_iterations,
                                     static_cast<float>(threshold), o.confidence, inliers,
                                     cv::SOLVEPNP_AP3P);
  if (!ok || inliers.size() < 6) return std::nullopt;
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(R, rotation);
  cv::cv2eigen(tvec, translation);
  return Rigid3d(Eigen::Quaterniond(rotation), translation);
}

// The correspondences of every sensor within the error limit at the frame's current pose.
int CountInliers(const MapState& state, const std::vector<std::vector<Correspondence>>& c,
                 double max_error_px) {
  int inliers = 0;
  for (const auto& sensor : c) {
    for (const Correspondence& x : sensor) {
      inliers += state.ReprojectionError(x.element, x.xyz) <= max_error_px ? 1 : 0;
    }
  }
  return inliers;
}

// Refines rig_from_world with the inliers of every sensor (points fixed).
void RefinePose(MapState& state, FrameId frame, const std::vector<std::vector<Correspondence>>& c,
                const RegistrationOptions& o) {
  Rigid3d& rig = state.rig_from_world.at(frame);
  std::size_t total = 0;
  for (const auto& sensor : c) total += sensor.size();
  std::vector<Eigen::Vector3d> points;  // held constant; the problem needs stable addresses
  points.reserve(total);
  ceres::Problem problem;
  int residuals = 0;
  for (const auto& sensor : c) {
    for (const Correspondence& x : sensor) {
      if (state.ReprojectionError(x.element, x.xyz) > o.max_error_px) continue;
      const ImageId image = x.element.image_id;
      const Rigid3d sensor_from_rig = state.SensorFromRig(image);
      auto* cost = new ceres::AutoDiffCostFunction<FixedCameraReprojection, 2, 4, 3, 3>(
          new FixedCameraReprojection(state.intrinsics.at(state.Input().images.at(image).camera_id),
                                      sensor_from_rig.rotation, sensor_from_rig.translation,
                                      state.Keypoint(x.element)));
      points.push_back(x.xyz);
      problem.AddResidualBlock(cost, new ceres::CauchyLoss(1.0), rig.rotation.coeffs().data(),
                               rig.translation.data(), points.back().data());
      problem.SetParameterBlockConstant(points.back().data());
      ++residuals;
    }
  }
  if (residuals == 0) return;
  problem.SetManifold(rig.rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
}

}  // namespace

bool RegisterFrame(MapState& state, FrameId frame, const RegistrationOptions& o) {
  const std::vector<std::vector<Correspondence>> c = Correspondences(state, frame);
  // RANSAC on each sensor; each hypothesis, as a rig pose, is scored by the inliers of every
  // sensor, so that a frame whose points are split between its cameras still registers.
  std::optional<Rigid3d> best;
  int best_inliers = -1;
  for (std::size_t s = 0; s < c.size(); ++s) {
    const std::uint64_t seed = (static_cast<std::uint64_t>(o.seed) << 32) ^
                               static_cast<std::uint64_t>(frame.value * 2 + s);
    const std::optional<Rigid3d> sensor_from_world = RansacPnp(state, c[s], o, seed);
    if (!sensor_from_world) continue;
    const ImageId image = state.Input().frames.at(frame).sensors[s].image_id;
    state.rig_from_world[frame] = state.SensorFromRig(image).Inverse() * *sensor_from_world;
    const int inliers = CountInliers(state, c, o.max_error_px);
    if (inliers > best_inliers) {
      best = state.rig_from_world[frame];
      best_inliers = inliers;
    }
  }
  if (!best) {
    state.rig_from_world.erase(frame);
    return false;
  }
  state.rig_from_world[frame] = *best;
  // Refine with both sensors twice: the second pass takes in the inliers the first one found.
  for (int pass = 0; pass < 2; ++pass) RefinePose(state, frame, c, o);
  if (CountInliers(state, c, o.max_error_px) < o.min_inliers) {
    state.rig_from_world.erase(frame);
    return false;
  }
  return true;
}

}  // namespace benthic
