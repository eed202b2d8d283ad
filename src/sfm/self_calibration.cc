// Self-calibration's stages, its degeneracy check and the check of given calibrations
// (sfm/self_calibration.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/core/logging.h"
#include "map_steps.h"

namespace benthic {
namespace {

constexpr int kCoverageCells = 10;   // the coverage grid's cells along each side
constexpr int kCheckIterations = 25;  // the calibration check's adjustment: its iterations,
constexpr int kCheckPoints = 1000;    // and its points (a focal length to a fraction of 1 %)

// A copy of the model with at most `max_points` of its points, spread evenly over the tracks;
// `kept` is the fraction kept.
MapState Subsampled(const MapState& state, int max_points, double* kept) {
  MapState copy = state;
  const int total = state.NumPoints();
  const int step = std::max(1, (total + max_points - 1) / std::max(1, max_points));
  int seen = 0;
  for (int t = 0; t < static_cast<int>(state.TrackSet().elements.size()); ++t) {
    if (!state.PointOf(t)) continue;
    if (seen++ % step != 0) copy.RemovePoint(t);
  }
  *kept = total > 0 ? static_cast<double>(copy.NumPoints()) / total : 1.0;
  return copy;
}

std::set<FrameId> AllFrames(const MapState& state) {
  std::set<FrameId> all;
  for (const auto& [f, pose] : state.rig_from_world) all.insert(f);
  return all;
}

// The cameras of the model's registered images, with the name of one of their images.
std::map<CameraId, std::string> ModelCameras(const MapState& state) {
  std::map<CameraId, std::string> cameras;
  for (const auto& [f, pose] : state.rig_from_world) {
    for (const SfmSensor& sensor : state.Input().frames.at(f).sensors) {
      const SfmImage& image = state.Input().images.at(sensor.image_id);
      cameras.emplace(image.camera_id, image.name);
    }
  }
  return cameras;
}

// The mean reprojection error (pixels) of `camera`'s observations.
double MeanError(const MapState& state, CameraId camera) {
  double sum = 0;
  int count = 0;
  for (int t = 0; t < static_cast<int>(state.TrackSet().elements.size()); ++t) {
    if (!state.PointOf(t)) continue;
    for (const TrackElement& e : state.PointOf(t)->observations) {
      if (state.Input().images.at(e.image_id).camera_id != camera) continue;
      sum += state.ReprojectionError(e, state.PointOf(t)->xyz);
      ++count;
    }
  }
  return count ? sum / count : 0;
}

// The fraction of a grid of image cells that hold an observation of `camera`.
double Coverage(const MapState& state, CameraId camera) {
  const Camera& c = state.Input().cameras.at(camera);
  std::vector<bool> hit(kCoverageCells * kCoverageCells, false);
  for (int t = 0; t < static_cast<int>(state.TrackSet().elements.size()); ++t) {
    if (!state.PointOf(t)) continue;
    for (const TrackElement& e : state.PointOf(t)->observations) {
      if (state.Input().images.at(e.image_id).camera_id != camera) continue;
      const Eigen::Vector2d& p = state.Keypoint(e);
      const int i = std::clamp(static_cast<int>(p.x() / c.width * kCoverageCells), 0, kCoverageCells - 1);
      const int j = std::clamp(static_cast<int>(p.y() / c.height * kCoverageCells), 0, kCoverageCells - 1);
      hit[j * kCoverageCells + i] = true;
    }
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), true)) / hit.size();
}

// The parameters whose deviations are above their limits (all free ones when singular).
std::vector<std::string> Unconstrained(const SelfCalibrationResult& r, const BundleOptions& b,
                                       const SelfCalibrationOptions& o) {
  std::vector<std::string> names;
  const bool distortion = b.self_distortion, centre = b.self_principal_point;
  if (!r.covariance || r.focal_std_px > o.max_focal_std * r.focal_px) names.push_back("focal");
  if (distortion && (!r.covariance || r.k1_std > o.max_distortion_std)) names.push_back("k1");
  if (distortion && (!r.covariance || r.k2_std > o.max_distortion_std)) names.push_back("k2");
  if (distortion && (!r.covariance || r.p1_std > o.max_distortion_std)) names.push_back("p1");
  if (distortion && (!r.covariance || r.p2_std > o.max_distortion_std)) names.push_back("p2");
  if (centre && (!r.covariance || r.cx_std_px > o.max_principal_point_std_px)) names.push_back("cx");
  if (centre && (!r.covariance || r.cy_std_px > o.max_principal_point_std_px)) names.push_back("cy");
  return names;
}

std::vector<SelfCalibrationResult> SelfCalibrate(const MapState& state, const MapperOptions& o,
                                                 const std::map<CameraId, std::string>& cameras) {
  BundleOptions bundle = o.bundle;
  SetSelfCalibrationStage(state, o, bundle);
  bundle.covariance = true;
  bundle.max_iterations = 0;  // the deviations at the model's own parameters
  double kept = 1;
  MapState copy = Subsampled(state, o.self_calibration.covariance_points, &kept);
  const BundleReport report = BundleAdjust(copy, AllFrames(copy), bundle);
  std::vector<SelfCalibrationResult> results;
  for (const auto& [c, name] : cameras) {
    if (!bundle.self_calibrated.count(c)) continue;
    const auto& k = state.intrinsics.at(c);
    SelfCalibrationResult r;
    r.camera_id = c;
    r.initial_focal_px = state.Input().cameras.at(c).Fx();
    r.focal_px = k[0];
    r.cx = k[2];
    r.cy = k[3];
    r.k1 = k[4];
    r.k2 = k[5];
    r.p1 = k[6];
    r.p2 = k[7];
    r.coverage = Coverage(state, c);
    const auto sigma = report.self_calibration_std.find(c);
    r.covariance = sigma != report.self_calibration_std.end();
    if (r.covariance) {
      // The deviations of the subsample, scaled to the whole model's points.
      const auto s = [&](int i) { return sigma->second[i] * std::sqrt(kept); };
      r.focal_std_px = s(kFocal);
      r.cx_std_px = s(kCx);
      r.cy_std_px = s(kCy);
      r.k1_std = s(kK1);
      r.k2_std = s(kK2);
      r.p1_std = s(kP1);
      r.p2_std = s(kP2);
    }
    r.unconstrained = Unconstrained(r, bundle, o.self_calibration);
    spdlog::info("sfm: camera {} ({}...) self-calibrated: f {:.2f} px (+- {:.2f}; guessed "
                 "{:.1f}), principal point {:.2f}, {:.2f}, k1 {:.5f} (+- {:.5f}), k2 {:.5f} "
                 "(+- {:.5f}), p1 {:.6f}, p2 {:.6f}{}; observations cover {:.0f} % of the "
                 "image", c.value, name, r.focal_px, r.focal_std_px, r.initial_focal_px, r.cx,
                 r.cy, r.k1, r.k1_std, r.k2, r.k2_std, r.p1, r.p2, r.covariance ? "" : " (no deviations: the covariance is singular)",
                 100 * r.coverage);
    if (!r.unconstrained.empty()) {
      std::string list;
      for (const std::string& p : r.unconstrained) list += (list.empty() ? "" : ", ") + p;
      spdlog::warn("sfm: camera {} ({}...): the data do not constrain its {} (the standard "
                   "deviation is above the limit{}): the value is a guess; a survey with more "
                   "relief, more viewing angles or observations nearer the image corners "
                   "would fix it", c.value, name, list, r.covariance ? "" : "; the covariance is singular");
    }
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<CalibrationCheckResult> CheckCalibrations(
    const MapState& state, const MapperOptions& o, const std::map<CameraId, std::string>& cameras) {
  BundleOptions bundle = o.bundle;
  // A few per cent is what is asked: the growing model's tolerance and fewer iterations do.
  bundle.function_tolerance = o.interim_tolerance;
  bundle.max_iterations = std::min(bundle.max_iterations, kCheckIterations);
  bundle.refine_intrinsics = false;
  bundle.self_distortion = false;
  bundle.self_principal_point = false;
  for (const auto& [c, name] : cameras) {
    if (!state.Input().guessed.count(c)) bundle.self_calibrated.insert(c);
  }
  // A model too small for self-calibration cannot check a focal length either.
  if (bundle.self_calibrated.empty() ||
      static_cast<int>(state.rig_from_world.size()) < o.self_calibration.focal_min_frames) {
    return {};
  }
  bundle.covariance = true;
  double kept = 1;
  MapState copy = Subsampled(state, kCheckPoints, &kept);
  std::map<CameraId, double> before;
  for (const CameraId c : bundle.self_calibrated) before[c] = MeanError(copy, c);
  const BundleReport report = BundleAdjust(copy, AllFrames(copy), bundle);
  std::vector<CalibrationCheckResult> results;
  for (const CameraId c : bundle.self_calibrated) {
    CalibrationCheckResult r;
    r.camera_id = c;
    r.focal_px = state.intrinsics.at(c)[0];
    r.preferred_focal_px = copy.intrinsics.at(c)[0];
    r.focal_change = r.preferred_focal_px / r.focal_px - 1;
    r.error_px = before.at(c);
    r.preferred_error_px = MeanError(copy, c);
    const auto sigma = report.self_calibration_std.find(c);
    r.preferred_focal_std_px = sigma == report.self_calibration_std.end()
                                   ? std::numeric_limits<double>::infinity()
                                   : sigma->second[kFocal] * std::sqrt(kept);
    // A warning needs a difference above the tolerance and above 3 sigma; the check is
    // conclusive when the data would find one as small as the tolerance.
    const double tolerance_px = o.self_calibration.check_tolerance * r.focal_px;
    const double difference_px = std::abs(r.preferred_focal_px - r.focal_px);
    r.conclusive = 3 * r.preferred_focal_std_px < tolerance_px;
    r.warn = difference_px > tolerance_px && difference_px > 3 * r.preferred_focal_std_px;
    const std::string& name = cameras.at(c);
    if (!r.warn && !r.conclusive) {
      spdlog::info("sfm: camera {} ({}...): the data do not constrain the focal length well "
                   "enough to check the calibration's ({:.1f} px; theirs {:.1f} +- {:.1f} px)",
                   c.value, name, r.focal_px, r.preferred_focal_px, r.preferred_focal_std_px);
    } else if (r.warn) {
      spdlog::warn("sfm: camera {} ({}...): the data prefer a focal length of {:.1f} px, {:.1f} "
                   "% {} the calibration's {:.1f} px (mean reprojection error {:.3f} px with it, "
                   "{:.3f} px with the data's): the calibration does not fit these images (one "
                   "made in air and used under water is about 25 % short); rerun with "
                   "--self-calibrate, or calibrate under water", c.value, name,
                   r.preferred_focal_px, 100 * std::abs(r.focal_change),
                   r.focal_change > 0 ? "above" : "below", r.focal_px, r.error_px,
                   r.preferred_error_px);
    } else {
      spdlog::info("sfm: camera {} ({}...): the calibration fits the data (their focal length "
                   "{:.1f} px, {:+.2f} % from the calibration's; reprojection error {:.3f} px, "
                   "{:.3f} with theirs)", c.value, name, r.preferred_focal_px,
                   100 * r.focal_change, r.error_px, r.preferred_error_px);
    }
    results.push_back(r);
  }
  return results;
}

}  // namespace

void SetSelfCalibrationStage(const MapState& state, const MapperOptions& o,
                             BundleOptions& bundle) {
  const SelfCalibrationOptions& s = o.self_calibration;
  bundle.self_calibrated.clear();
  if (static_cast<int>(state.rig_from_world.size()) >= s.focal_min_frames) {
    bundle.self_calibrated = state.Input().guessed;
  }
  bundle.self_distortion = state.NumPoints() >= s.distortion_min_points;
  bundle.self_principal_point = s.principal_point && bundle.self_distortion;
}

IntrinsicsReport ReportIntrinsics(const MapState& state, const MapperOptions& o) {
  const std::map<CameraId, std::string> cameras = ModelCameras(state);
  IntrinsicsReport report;
  report.self_calibration = SelfCalibrate(state, o, cameras);
  if (o.self_calibration.check) report.checks = CheckCalibrations(state, o, cameras);
  return report;
}

}  // namespace benthic
