#include "benthic/sfm/incremental_mapper.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "map_steps.h"

namespace benthic {
namespace {

// Frames that share a track with `frame`, with the number of shared tracks.
std::map<FrameId, int> Neighbours(const MapState& state, FrameId frame) {
  std::map<FrameId, int> shared;
  for (const int t : state.TracksOfFrame(frame)) {
    std::set<FrameId> frames;
    for (const TrackElement& e : state.TrackSet().elements[t]) frames.insert(state.Slot(e.image_id).frame_id);
    for (const FrameId f : frames) {
      if (f != frame) ++shared[f];
    }
  }
  return shared;
}

// Stereo: the free frame with the most tracks shared with other frames, with its stereo points.
bool StartStereo(MapState& state, const std::set<FrameId>& free, const MapperOptions& o) {
  std::vector<std::pair<int, FrameId>> ranked;
  for (const FrameId f : free) {
    int connected = 0;
    for (const auto& [other, n] : Neighbours(state, f)) {
      if (free.count(other)) connected += n;
    }
    ranked.emplace_back(-connected, f);
  }
  std::sort(ranked.begin(), ranked.end());
  for (const auto& [score, f] : ranked) {
    if (score == 0) break;
    state.rig_from_world[f] = Rigid3d();
    TriangulationOptions t = o.triangulation;
    TriangulateFrame(state, f, t);
    if (state.NumPoints() >= o.init_min_points) {
      state.gauge_frame = f;
      spdlog::info("sfm: start from frame {} with {} stereo points", f.value, state.NumPoints());
      return true;
    }
    for (const int track : state.TracksOfFrame(f)) state.RemovePoint(track);
    state.rig_from_world.erase(f);
  }
  return false;
}

// b_from_a of a pair from its inliers' rays: the essential matrix (RANSAC) and recoverPose.
// For databases whose verified pairs carry no relative pose (colmap's matchers store none).
std::optional<Rigid3d> EstimateRelativePose(const MapState& state, const SfmPair& pair,
                                            const MapperOptions& o) {
  const Camera ca = state.CameraOf(pair.a), cb = state.CameraOf(pair.b);
  std::vector<cv::Point2d> ra, rb;
  for (const auto& [i, j] : pair.matches) {
    const Eigen::Vector3d x = CameraRayFromImage(ca, state.Input().images.at(pair.a).keypoints[i]);
    const Eigen::Vector3d y = CameraRayFromImage(cb, state.Input().images.at(pair.b).keypoints[j]);
    ra.emplace_back(x.x(), x.y());
    rb.emplace_back(y.x(), y.y());
  }
  if (ra.size() < 8) return std::nullopt;
  const double threshold = o.registration.max_error_px / (0.5 * (ca.Fx() + cb.Fx()));
  cv::Mat mask;
  const cv::Mat E = cv::findEssentialMat(ra, rb, 1.0, cv::Point2d(0, 0), cv::RANSAC, 0.9999,
                                         threshold, mask);
  if (E.rows != 3 || E.cols != 3) return std::nullopt;
  cv::Mat R, t;
  if (cv::recoverPose(E, ra, rb, R, t, 1.0, cv::Point2d(0, 0), mask) < 8) return std::nullopt;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  cv::cv2eigen(R, rotation);
  cv::cv2eigen(t, translation);
  return Rigid3d(Eigen::Quaterniond(rotation), translation);
}

// Mono: a verified pair of free frames with enough parallax, posed by its relative pose (the
// one stored with the pair, else estimated from its inliers).
bool StartMono(MapState& state, const std::set<FrameId>& free, const MapperOptions& o,
               double* best_angle_deg) {
  std::vector<const SfmPair*> pairs;
  for (const SfmPair& p : state.Input().pairs) {
    if (free.count(state.Slot(p.a).frame_id) && free.count(state.Slot(p.b).frame_id)) {
      pairs.push_back(&p);
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const SfmPair* x, const SfmPair* y) {
    return x->matches.size() > y->matches.size();
  });
  TriangulationOptions t = o.triangulation;
  t.min_angle_deg = 0;  // the start's median angle is checked instead
  for (std::size_t i = 0; i < pairs.size() && i < 200; ++i) {
    const FrameId fa = state.Slot(pairs[i]->a).frame_id, fb = state.Slot(pairs[i]->b).frame_id;
    std::optional<Rigid3d> pose = pairs[i]->b_from_a;
    if (!pose || pose->translation.norm() < 1e-12) pose = EstimateRelativePose(state, *pairs[i], o);
    if (!pose || pose->translation.norm() < 1e-12) continue;
    Rigid3d b_from_a = *pose;
    b_from_a.translation.normalize();
    state.rig_from_world[fa] = Rigid3d();
    state.rig_from_world[fb] = b_from_a;
    TriangulateFrame(state, fb, t);
    std::vector<double> angles;
    for (const int track : state.TracksOfFrame(fb)) {
      if (state.PointOf(track)) {
        angles.push_back(TriangulationAngle(Eigen::Vector3d::Zero(), CentreOf(b_from_a),
                                            state.PointOf(track)->xyz) * 180 / M_PI);
      }
    }
    double median = 0;
    if (!angles.empty()) {
      std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
      median = angles[angles.size() / 2];
    }
    *best_angle_deg = std::max(*best_angle_deg, median);
    if (static_cast<int>(angles.size()) >= o.init_min_points && median >= o.init_min_angle_deg) {
      state.gauge_frame = fa;
      state.scale_frame = fb;
      // The translation's largest component is held: it fixes the scale.
      b_from_a.translation.cwiseAbs().maxCoeff(&state.scale_axis);
      spdlog::info("sfm: start from images {} and {} ({} points, median angle {:.1f} deg)",
                   pairs[i]->a.value, pairs[i]->b.value, angles.size(), median);
      return true;
    }
    for (const int track : state.TracksOfFrame(fb)) state.RemovePoint(track);
    state.rig_from_world.clear();
  }
  return false;
}

// The model as a Reconstruction (point ids 1, 2, ... in track order).
Reconstruction ToReconstruction(const MapState& state) {
  const SfmInput& input = state.Input();
  Reconstruction model;
  for (const auto& [frame, pose] : state.rig_from_world) {
    const SfmFrame& f = input.frames.at(frame);
    for (const SfmSensor& sensor : f.sensors) {
      const SfmImage& image = input.images.at(sensor.image_id);
      ModelImage m{image.image_id, image.camera_id, image.name, state.CamFromWorld(image.image_id),
                   image.keypoints, std::vector<Point3DId>(image.keypoints.size())};
      model.images.emplace(image.image_id, std::move(m));
      model.cameras.emplace(image.camera_id, state.CameraOf(image.image_id));
    }
    if (input.stereo) {
      model.frames[frame] = ModelFrame{frame, f.rig_id, f.sensors[0].image_id,
                                       f.sensors[1].image_id, pose};
      const Camera& left = input.cameras.at(input.images.at(f.sensors[0].image_id).camera_id);
      const Camera& right = input.cameras.at(input.images.at(f.sensors[1].image_id).camera_id);
      model.rigs[f.rig_id] = ModelRig{f.rig_id, left.camera_id, right.camera_id,
                                      state.right_from_left.at(f.rig_id)};
    }
  }
  std::int64_t next_id = 1;
  for (int t = 0; t < static_cast<int>(state.TrackSet().elements.size()); ++t) {
    if (!state.PointOf(t)) continue;
    const MapPoint& p = *state.PointOf(t);
    const Point3DId id(next_id++);
    Point3D point;
    point.xyz = p.xyz;
    point.track = p.observations;
    double error = 0;
    for (const TrackElement& e : p.observations) {
      model.images.at(e.image_id).point3d_ids[e.point2d_idx] = id;
      error += state.ReprojectionError(e, p.xyz);
    }
    point.error = error / p.observations.size();
    model.points.emplace(id, std::move(point));
  }
  return model;
}

// Wall seconds spent in each step of growing one model, for the debug log.
struct StepTimes {
  double registration = 0, triangulation = 0, local = 0, global = 0;
  int local_count = 0, local_iterations = 0;    // local adjustments, and their iterations
  int global_count = 0, global_iterations = 0;  // global adjustments, and their iterations
};

// Adds the seconds from its making to its end to `sum`.
class StepTimer {
 public:
  explicit StepTimer(double& sum) : sum_(sum), start_(std::chrono::steady_clock::now()) {}
  ~StepTimer() {
    sum_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  StepTimer(const StepTimer&) = delete;
  StepTimer& operator=(const StepTimer&) = delete;

 private:
  double& sum_;
  std::chrono::steady_clock::time_point start_;
};

class Mapper {
 public:
  Mapper(const SfmInput& input, const Tracks& tracks, const MapperOptions& o, ProgressSink& sink)
      : input_(input), tracks_(tracks), o_(o), sink_(sink) {}

  // One model grown from the free frames; nullopt when no start is possible.
  std::optional<MapperModel> Grow(std::set<FrameId>& free, double* best_angle_deg) {
    MapState state(input_, tracks_);
    times_ = {};
    stage_ = {};
    const bool started = input_.stereo ? StartStereo(state, free, o_)
                                       : StartMono(state, free, o_, best_angle_deg);
    if (!started) return std::nullopt;
    if (!input_.stereo) GlobalAdjust(state, o_.bundle.function_tolerance);  // the two-view start
    Progress progress(sink_, "sfm", "register frames", free.size());
    progress.Advance(state.rig_from_world.size());
    std::map<FrameId, int> attempts;
    std::size_t last_global = state.rig_from_world.size();
    while (true) {
      std::optional<FrameId> next;
      {
        StepTimer timer(times_.registration);
        next = RegisterNext(state, free, attempts);
      }
      if (!next) break;
      progress.Advance();
      {
        StepTimer timer(times_.triangulation);
        TriangulateFrame(state, *next, o_.triangulation);
      }
      LocalAdjust(state, *next);
      if (state.rig_from_world.size() >= o_.global_growth * last_global) {
        GlobalAdjust(state, o_.interim_tolerance);
        last_global = state.rig_from_world.size();
      }
    }
    // Once more when the first one's filtering or re-triangulation changed the points: otherwise
    // it would start where the first one stopped.
    const double final_tolerance = o_.bundle.function_tolerance;
    if (GlobalAdjust(state, final_tolerance) > 0) GlobalAdjust(state, final_tolerance);
    progress.Finish();
    const auto mean = [](int sum, int count) {
      return count ? static_cast<double>(sum) / count : 0.0;
    };
    spdlog::debug("sfm: a model of {} frames: registration {:.1f} s, triangulation {:.1f} s, "
                  "local adjustments {:.1f} s ({:.2f} iterations each), global adjustments "
                  "{:.1f} s ({} of {:.2f} iterations; each adjustment with its filtering)",
                  state.rig_from_world.size(), times_.registration, times_.triangulation,
                  times_.local, mean(times_.local_iterations, times_.local_count), times_.global,
                  times_.global_count, mean(times_.global_iterations, times_.global_count));
    for (const auto& [f, pose] : state.rig_from_world) free.erase(f);
    return MapperModel{ToReconstruction(state), {}, ReportIntrinsics(state, o_)};
  }

 private:
  // Tries the free frames that see the most points, best first.
  std::optional<FrameId> RegisterNext(MapState& state, const std::set<FrameId>& free,
                                      std::map<FrameId, int>& attempts) {
    std::vector<std::pair<int, FrameId>> ranked;
    for (const FrameId f : free) {
      if (state.IsRegistered(f) || attempts[f] >= o_.max_attempts) continue;
      const int visible = state.VisiblePoints(f);
      if (visible >= o_.registration.min_inliers) ranked.emplace_back(-visible, f);
    }
    std::sort(ranked.begin(), ranked.end());
    for (const auto& [score, f] : ranked) {
      if (RegisterFrame(state, f, o_.registration)) return f;
      ++attempts[f];
    }
    return std::nullopt;
  }

  void LocalAdjust(MapState& state, FrameId frame) {
    StepTimer timer(times_.local);
    std::vector<std::pair<int, FrameId>> ranked;
    for (const auto& [f, n] : Neighbours(state, frame)) {
      if (state.IsRegistered(f)) ranked.emplace_back(-n, f);
    }
    std::sort(ranked.begin(), ranked.end());
    std::set<FrameId> variable{frame};
    for (std::size_t i = 0; i < ranked.size() && static_cast<int>(i) < o_.local_frames; ++i) {
      variable.insert(ranked[i].second);
    }
    const BundleReport r = BundleAdjust(state, variable, Bundle(state, o_.interim_tolerance));
    times_.local_iterations += r.iterations;
    ++times_.local_count;
    FilterPoints(state, o_.triangulation, variable);
  }

  // The bundle adjustment options, ending at `tolerance`, with the guessed cameras'
  // parameters that move at this point of the model's growth (logged when they change).
  BundleOptions Bundle(const MapState& state, double tolerance) {
    BundleOptions bundle = o_.bundle;
    bundle.function_tolerance = tolerance;
    SetSelfCalibrationStage(state, o_, bundle);
    if (!bundle.self_calibrated.empty() && !stage_.focal) {
      spdlog::info("sfm: self-calibration: the focal length of {} guessed camera(s) moves from "
                   "now on ({} frames)", bundle.self_calibrated.size(), state.rig_from_world.size());
    }
    if (!bundle.self_calibrated.empty() && bundle.self_distortion && !stage_.distortion) {
      spdlog::info("sfm: self-calibration: k1, k2, p1, p2{} move from now on ({} points)",
                   bundle.self_principal_point ? " and the principal point" : "",
                   state.NumPoints());
    }
    stage_.focal = stage_.focal || !bundle.self_calibrated.empty();
    stage_.distortion = stage_.distortion || (stage_.focal && bundle.self_distortion);
    return bundle;
  }

  // Adjusts every frame until an iteration changes the cost by less than `tolerance` (relative);
  // returns the observations its filtering removed plus the points it re-triangulated.
  int GlobalAdjust(MapState& state, double tolerance) {
    StepTimer timer(times_.global);
    std::set<FrameId> all;
    for (const auto& [f, pose] : state.rig_from_world) all.insert(f);
    const BundleReport r = BundleAdjust(state, all, Bundle(state, tolerance));
    times_.global_iterations += r.iterations;
    ++times_.global_count;
    const int removed = FilterPoints(state, o_.triangulation);
    const int added = RetriangulateAll(state, o_.triangulation);
    spdlog::debug("sfm: global adjustment of {} frames, {} points: cost {:.6g} -> {:.6g} in {} "
                  "iterations{}; {} observations filtered, {} points re-triangulated",
                  r.frames, r.points, r.initial_cost, r.final_cost, r.iterations,
                  r.converged ? "" : " (not converged)", removed, added);
    return removed + added;
  }

  const SfmInput& input_;
  const Tracks& tracks_;
  const MapperOptions& o_;
  ProgressSink& sink_;
  StepTimes times_;
  struct {
    bool focal = false, distortion = false;  // self-calibration's stages reached (logged)
  } stage_;
};

}  // namespace

std::vector<MapperModel> RunMapper(const SfmInput& input, const Tracks& tracks,
                                   const MapperOptions& options, ProgressSink& progress) {
  std::set<FrameId> free;
  for (const auto& [id, frame] : input.frames) free.insert(id);
  Mapper mapper(input, tracks, options, progress);
  std::vector<MapperModel> models;
  double best_angle_deg = 0;
  std::size_t largest_dropped = 0;
  for (int m = 0; m < options.max_models && free.size() >= 1; ++m) {
    std::optional<MapperModel> model = mapper.Grow(free, &best_angle_deg);
    if (!model) break;
    const std::size_t frames =
        input.stereo ? model->model.frames.size() : model->model.images.size();
    if (static_cast<int>(frames) >= options.min_model_frames) {
      models.push_back(std::move(*model));
    } else {
      largest_dropped = std::max(largest_dropped, frames);
    }
  }
  if (models.empty() && largest_dropped > 0) {
    throw BadInput("sfm: every model found was smaller than --min-model-frames " +
                   std::to_string(options.min_model_frames) + " (the largest had " +
                   std::to_string(largest_dropped) + " frames): the frames are too weakly "
                   "connected by the matches (see benthic-match's counts)");
  }
  if (models.empty()) {
    if (!input.stereo && best_angle_deg < options.init_min_angle_deg) {
      throw BadInput("sfm: no image pair has enough parallax for a two-view start (best median "
                     "triangulation angle " + std::to_string(best_angle_deg) + " deg, at least " +
                     std::to_string(options.init_min_angle_deg) + " needed): the camera may only "
                     "have rotated, or the images overlap too little; lower --init-min-angle to "
                     "accept a weaker start");
    }
    throw BadInput("sfm: no model could be started: no frame has " +
                   std::to_string(options.init_min_points) + " triangulated points with "
                   "matches to another frame (see benthic-match's counts)");
  }
  std::stable_sort(models.begin(), models.end(), [](const auto& a, const auto& b) {
    return a.model.images.size() > b.model.images.size();
  });
  for (MapperModel& m : models) {
    for (const auto& [id, frame] : input.frames) {
      if (!m.model.images.count(frame.sensors[0].image_id)) m.unregistered.push_back(id);
    }
  }
  return models;
}

}  // namespace benthic
