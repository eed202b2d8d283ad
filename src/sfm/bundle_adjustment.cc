#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"
#include "map_steps.h"

namespace benthic {
namespace {

constexpr double kMinResidualSigmaPx = 0.1;  // the floor of the residuals' deviation (covariance)

class Problem {
 public:
  Problem(MapState& state, const BundleOptions& options) : state_(state), options_(options) {
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_ = std::make_unique<ceres::Problem>(problem_options);
    loss_ = std::make_unique<ceres::CauchyLoss>(options.loss_px);
  }

  void AddObservation(const TrackElement& e, MapPoint& point) {
    const ImageId image = e.image_id;
    const ImageSlot& slot = state_.Slot(image);
    Rigid3d& rig = state_.rig_from_world.at(slot.frame_id);
    double* k = state_.intrinsics.at(state_.Input().images.at(image).camera_id).data();
    const Eigen::Vector2d& observed = state_.Keypoint(e);
    const double weight = options_.scale_sigma_px > 0
                              ? 1 / std::max(1.0, state_.KeypointScale(e) / options_.scale_sigma_px)
                              : 1.0;
    if (options_.self_calibrated.count(state_.Input().images.at(image).camera_id)) {
      AddSelfCalibrated(image, slot, rig, observed, weight, point);
      return;
    }
    // Held blocks enter as constants of the residual where they can: automatic differentiation
    // carries a derivative for every number of every block, held or not.
    if (!options_.refine_intrinsics && (!options_.refine_rig || slot.sensor == 0)) {
      const Rigid3d sensor = state_.SensorFromRig(image);
      problem_->AddResidualBlock(
          new ceres::AutoDiffCostFunction<FixedCameraReprojection, 2, 4, 3, 3>(
              new FixedCameraReprojection(
                  state_.intrinsics.at(state_.Input().images.at(image).camera_id),
                  sensor.rotation, sensor.translation, observed, weight)),
          loss_.get(), rig.rotation.coeffs().data(), rig.translation.data(), point.xyz.data());
    } else if (!options_.refine_intrinsics) {
      Rigid3d& sensor = state_.right_from_left.at(state_.Input().frames.at(slot.frame_id).rig_id);
      problem_->AddResidualBlock(
          new ceres::AutoDiffCostFunction<FixedIntrinsicsRigReprojection, 2, 4, 3, 4, 3, 3>(
              new FixedIntrinsicsRigReprojection(
                  state_.intrinsics.at(state_.Input().images.at(image).camera_id), observed,
                  weight)),
          loss_.get(), sensor.rotation.coeffs().data(), sensor.translation.data(),
          rig.rotation.coeffs().data(), rig.translation.data(), point.xyz.data());
      rigs_.insert(state_.Input().frames.at(slot.frame_id).rig_id);
    } else if (slot.sensor == 0) {
      problem_->AddResidualBlock(
          new ceres::AutoDiffCostFunction<Reprojection, 2, kIntrinsicsSize, 4, 3, 3>(
              new Reprojection(observed, weight)),
          loss_.get(), k, rig.rotation.coeffs().data(), rig.translation.data(), point.xyz.data());
      cameras_.insert(state_.Input().images.at(image).camera_id);
    } else {
      Rigid3d& sensor = state_.right_from_left.at(state_.Input().frames.at(slot.frame_id).rig_id);
      problem_->AddResidualBlock(
          new ceres::AutoDiffCostFunction<RigReprojection, 2, kIntrinsicsSize, 4, 3, 4, 3, 3>(
              new RigReprojection(observed, weight)),
          loss_.get(), k, sensor.rotation.coeffs().data(), sensor.translation.data(),
          rig.rotation.coeffs().data(), rig.translation.data(), point.xyz.data());
      cameras_.insert(state_.Input().images.at(image).camera_id);
      rigs_.insert(state_.Input().frames.at(slot.frame_id).rig_id);
    }
    frames_.insert(slot.frame_id);
    ++residuals_;
  }

  // Which blocks move: the variable frames' poses (not the gauge), and the calibration when asked.
  void SetVariables(const std::set<FrameId>& variable) {
    const std::set<FrameId> held = HeldFrames(variable);
    for (const FrameId f : frames_) {
      Rigid3d& rig = state_.rig_from_world.at(f);
      problem_->SetManifold(rig.rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
      if (held.count(f)) {
        problem_->SetParameterBlockConstant(rig.rotation.coeffs().data());
        problem_->SetParameterBlockConstant(rig.translation.data());
      } else if (f == state_.scale_frame) {
        problem_->SetManifold(rig.translation.data(),
                              new ceres::SubsetManifold(3, {state_.scale_axis}));
      }
    }
    for (const CameraId c : cameras_) SetIntrinsics(c);
    for (auto& [c, block] : free_) SetSelfCalibrated(c, block);
    for (const RigId r : rigs_) SetRig(r);
  }

  // The self-calibrated cameras' parameters back into the state.
  void StoreSelfCalibrated() {
    for (const auto& [c, block] : free_) SetFromSelfCalibrationBlock(block, state_.intrinsics.at(c));
  }

  // The self-calibrated parameters' standard deviations (BundleReport::self_calibration_std).
  void Covariances(BundleReport& report) {
    ceres::Problem::EvaluateOptions plain;
    plain.apply_loss_function = false;
    double cost = 0;
    problem_->Evaluate(plain, &cost, nullptr, nullptr, nullptr);
    const double dof = std::max(1, problem_->NumResiduals() - problem_->NumParameters());
    // The residuals' variance, at least (0.1 px)^2: keypoints are never located better, and on
    // noise-free input a weak constraint would otherwise look like a strong one.
    const double variance = std::max(kMinResidualSigmaPx * kMinResidualSigmaPx, 2 * cost / dof);
    for (auto& [c, block] : free_) {
      ceres::Covariance::Options o;
      o.algorithm_type = ceres::SPARSE_QR;
      o.num_threads = std::max(1, options_.threads);
      ceres::Covariance covariance(o);
      const std::vector<std::pair<const double*, const double*>> blocks{{block.data(), block.data()}};
      if (!covariance.Compute(blocks, problem_.get())) continue;
      double matrix[kSelfCalibrationSize * kSelfCalibrationSize];
      if (!covariance.GetCovarianceBlock(block.data(), block.data(), matrix)) continue;
      std::array<double, kSelfCalibrationSize>& sigma = report.self_calibration_std[c];
      for (int i = 0; i < kSelfCalibrationSize; ++i) {
        sigma[i] = std::sqrt(std::max(0.0, matrix[i * kSelfCalibrationSize + i] * variance));
      }
    }
  }

  BundleReport Solve(int variable_frames) {
    ceres::Solver::Options o;
    o.max_num_iterations = options_.max_iterations;
    o.function_tolerance = options_.function_tolerance;
    o.num_threads = std::max(1, options_.threads);
    o.logging_type = ceres::SILENT;
    if (variable_frames > options_.iterative_above) {
      o.linear_solver_type = ceres::ITERATIVE_SCHUR;
      o.preconditioner_type = ceres::SCHUR_JACOBI;
    } else {
      o.linear_solver_type = ceres::SPARSE_SCHUR;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(o, problem_.get(), &summary);
    if (!summary.IsSolutionUsable()) {
      throw InternalError("bundle adjustment failed: " + summary.message);
    }
    BundleReport report;
    report.frames = variable_frames;
    report.residuals = residuals_;
    report.initial_cost = summary.initial_cost;
    report.final_cost = summary.final_cost;
    report.iterations = static_cast<int>(summary.iterations.size());
    report.converged = summary.termination_type == ceres::CONVERGENCE;
    return report;
  }

 private:
  // The frames whose poses stay: those outside `variable` that see the points, and the gauge
  // frame. When too few of them take part to fix the gauge (one frame in stereo; in mono two,
  // or the start pair with its held scale), the first variable frames are held as well.
  std::set<FrameId> HeldFrames(const std::set<FrameId>& variable) const {
    std::set<FrameId> held;
    for (const FrameId f : frames_) {
      if (!variable.count(f) || f == state_.gauge_frame) held.insert(f);
    }
    const bool scale_held = frames_.count(state_.gauge_frame) && frames_.count(state_.scale_frame);
    const std::size_t needed = !state_.Input().stereo && !scale_held ? 2 : 1;
    for (const FrameId f : frames_) {
      if (held.size() >= needed) break;
      held.insert(f);
    }
    return held;
  }

  // An observation of a self-calibrated camera: its free parameters are a block of their own.
  void AddSelfCalibrated(ImageId image, const ImageSlot& slot, Rigid3d& rig,
                         const Eigen::Vector2d& observed, double weight, MapPoint& point) {
    const CameraId c = state_.Input().images.at(image).camera_id;
    const std::array<double, kIntrinsicsSize>& k = state_.intrinsics.at(c);
    auto [entry, added] = free_.try_emplace(c);
    if (added) entry->second = SelfCalibrationBlock(k);
    double* free = entry->second.data();
    if (slot.sensor == 0 || !options_.refine_rig) {
      const Rigid3d sensor = state_.SensorFromRig(image);
      problem_->AddResidualBlock(
          new ceres::AutoDiffCostFunction<SelfCalibratedReprojection, 2, kSelfCalibrationSize, 4,
                                          3, 3>(new SelfCalibratedReprojection(
              k, sensor.rotation, sensor.translation, observed, weight)),
          loss_.get(), free, rig.rotation.coeffs().data(), rig.translation.data(),
          point.xyz.data());
    } else {
      const RigId rig_id = state_.Input().frames.at(slot.frame_id).rig_id;
      Rigid3d& sensor = state_.right_from_left.at(rig_id);
      problem_->AddResidualBlock(
          new ceres::AutoDiffCostFunction<SelfCalibratedRigReprojection, 2, kSelfCalibrationSize,
                                          4, 3, 4, 3, 3>(
              new SelfCalibratedRigReprojection(k, observed, weight)),
          loss_.get(), free, sensor.rotation.coeffs().data(), sensor.translation.data(),
          rig.rotation.coeffs().data(), rig.translation.data(), point.xyz.data());
      rigs_.insert(rig_id);
    }
    frames_.insert(slot.frame_id);
    ++residuals_;
  }

  // The focal length moves; the principal point and the distortion (k1, k2, p1, p2) as the
  // options say (the distortion only in a model that has it).
  void SetSelfCalibrated(CameraId c, std::array<double, kSelfCalibrationSize>& block) {
    std::vector<int> fixed;
    if (!options_.self_principal_point) fixed.insert(fixed.end(), {kCx, kCy});
    if (!options_.self_distortion || state_.Input().cameras.at(c).params.size() < 8) {
      fixed.insert(fixed.end(), {kK1, kK2, kP1, kP2});
    }
    if (!fixed.empty()) {
      problem_->SetManifold(block.data(), new ceres::SubsetManifold(kSelfCalibrationSize, fixed));
    }
  }

  void SetIntrinsics(CameraId c) {
    auto& k = state_.intrinsics.at(c);
    if (!options_.refine_intrinsics) {
      problem_->SetParameterBlockConstant(k.data());
      return;
    }
    // Focal lengths and the coefficients the camera's model has move; the principal point and
    // the padding stay. A prior at the calibrated values keeps them near it.
    const Camera& camera = state_.Input().cameras.at(c);
    std::vector<int> fixed{2, 3};
    for (int i = static_cast<int>(camera.params.size()); i < kIntrinsicsSize; ++i) fixed.push_back(i);
    problem_->SetManifold(k.data(), new ceres::SubsetManifold(kIntrinsicsSize, fixed));
    std::vector<int> indices;
    std::vector<double> prior, sigmas;
    for (int i = 0; i < static_cast<int>(camera.params.size()); ++i) {
      if (i == 2 || i == 3) continue;
      indices.push_back(i);
      prior.push_back(camera.params[i]);
      sigmas.push_back(i < 2 ? options_.focal_prior * camera.params[i] : options_.distortion_prior);
    }
    auto* cost = new ceres::AutoDiffCostFunction<ParameterPrior, ceres::DYNAMIC, kIntrinsicsSize>(
        new ParameterPrior(prior, indices, sigmas), static_cast<int>(indices.size()));
    problem_->AddResidualBlock(cost, nullptr, k.data());
  }

  void SetRig(RigId rig_id) {
    Rigid3d& sensor = state_.right_from_left.at(rig_id);
    problem_->SetManifold(sensor.rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
    if (!options_.refine_rig) {
      problem_->SetParameterBlockConstant(sensor.rotation.coeffs().data());
      problem_->SetParameterBlockConstant(sensor.translation.data());
      return;
    }
    const Rigid3d calibrated = state_.Input().right_from_left.at(rig_id);
    const double sigma_q = std::sin(options_.rig_prior_deg * M_PI / 180 / 2);
    const Eigen::Vector4d q = calibrated.rotation.coeffs();
    problem_->AddResidualBlock(
        new ceres::AutoDiffCostFunction<ParameterPrior, 4, 4>(new ParameterPrior(
            {q[0], q[1], q[2], q[3]}, {0, 1, 2, 3}, {sigma_q, sigma_q, sigma_q, sigma_q})),
        nullptr, sensor.rotation.coeffs().data());
    const Eigen::Vector3d& t = calibrated.translation;
    const double s = options_.rig_prior_m;
    problem_->AddResidualBlock(new ceres::AutoDiffCostFunction<ParameterPrior, 3, 3>(
                                   new ParameterPrior({t[0], t[1], t[2]}, {0, 1, 2}, {s, s, s})),
                               nullptr, sensor.translation.data());
  }

  MapState& state_;
  const BundleOptions& options_;
  std::unique_ptr<ceres::Problem> problem_;
  std::unique_ptr<ceres::LossFunction> loss_;
  std::set<FrameId> frames_;
  std::set<CameraId> cameras_;
  std::map<CameraId, std::array<double, kSelfCalibrationSize>> free_;  // self-calibrated
  std::set<RigId> rigs_;
  int residuals_ = 0;
};

}  // namespace

BundleReport BundleAdjust(MapState& state, const std::set<FrameId>& variable,
                          const BundleOptions& options) {
  Problem problem(state, options);
  int points = 0;
  std::set<int> tracks;
  for (const FrameId f : variable) {
    for (const int t : state.TracksOfFrame(f)) {
      if (state.PointOf(t)) tracks.insert(t);
    }
  }
  for (const int t : tracks) {
    MapPoint& point = state.MutablePoint(t);
    for (const TrackElement& e : point.observations) problem.AddObservation(e, point);
    ++points;
  }
  if (points == 0) return {};
  problem.SetVariables(variable);
  BundleReport report = problem.Solve(static_cast<int>(variable.size()));
  problem.StoreSelfCalibrated();
  if (options.covariance) problem.Covariances(report);
  report.points = points;
  return report;
}

}  // namespace benthic
