#include <Eigen/SVD>
#include <cmath>

#include "map_steps.h"

namespace benthic {

std::optional<Eigen::Vector3d> TriangulateRays(const std::vector<Rigid3d>& cam_from_world,
                                               const std::vector<Eigen::Vector3d>& rays) {
  if (rays.size() < 2) return std::nullopt;
  // Each ray (x, y, 1) gives x * P3 - P1 = 0 and y * P3 - P2 = 0 for P = [R | t].
  Eigen::MatrixXd A(2 * rays.size(), 4);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = cam_from_world[i].rotation.toRotationMatrix();
    P.col(3) = cam_from_world[i].translation;
    const Eigen::Vector3d r = rays[i] / rays[i].z();
    A.row(2 * i) = r.x() * P.row(2) - P.row(0);
    A.row(2 * i + 1) = r.y() * P.row(2) - P.row(1);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  if (std::abs(X(3)) < 1e-12) return std::nullopt;  // a point at infinity
  return Eigen::Vector3d(X.head<3>() / X(3));
}

namespace {

std::optional<Eigen::Vector3d> Triangulate(const MapState& state,
                                           const std::vector<TrackElement>& elements) {
  std::vector<Rigid3d> poses;
  std::vector<Eigen::Vector3d> rays;
  for (const TrackElement& e : elements) {
    poses.push_back(state.CamFromWorld(e.image_id));
    rays.push_back(CameraRayFromImage(state.CameraOf(e.image_id), state.Keypoint(e)));
  }
  return TriangulateRays(poses, rays);
}

// True when some two observations' rays meet at `min_angle_deg` or more. It stops at the
// first such pair: long tracks would otherwise cost the square of their length at every
// filtering.
bool HasAngle(const MapState& state, const std::vector<TrackElement>& elements,
              const Eigen::Vector3d& xyz, double min_angle_deg) {
  const double min_angle = min_angle_deg * M_PI / 180;
  std::vector<Eigen::Vector3d> centres;
  for (const TrackElement& e : elements) {
    const Eigen::Vector3d c = CentreOf(state.CamFromWorld(e.image_id));
    for (const Eigen::Vector3d& other : centres) {
      if (TriangulationAngle(other, c, xyz) >= min_angle) return true;
    }
    centres.push_back(c);
  }
  return false;
}

std::vector<TrackElement> Fitting(const MapState& state, const std::vector<TrackElement>& elements,
                                  const Eigen::Vector3d& xyz, double max_error_px) {
  std::vector<TrackElement> fit;
  for (const TrackElement& e : elements) {
    if (state.ReprojectionError(e, xyz) <= max_error_px) fit.push_back(e);
  }
  return fit;
}

// Accepts `elements` as a point when they triangulate, all fit and the angle is enough.
bool Accept(MapState& state, int track, const std::vector<TrackElement>& elements,
            const TriangulationOptions& o) {
  const auto xyz = Triangulate(state, elements);
  if (!xyz) return false;
  if (Fitting(state, elements, *xyz, o.max_error_px).size() != elements.size()) return false;
  if (!HasAngle(state, elements, *xyz, o.min_angle_deg)) return false;
  state.SetPoint(track, MapPoint{*xyz, elements});
  return true;
}

}  // namespace

bool TriangulateTrack(MapState& state, int track, const TriangulationOptions& o) {
  std::vector<TrackElement> registered;
  for (const TrackElement& e : state.TrackSet().elements[track]) {
    if (state.IsRegistered(e.image_id)) registered.push_back(e);
  }
  if (registered.size() < 2) return false;
  if (Accept(state, track, registered, o)) return true;
  if (registered.size() == 2) return false;
  // An outlier among the observations: start from the pair whose point most others fit.
  std::vector<TrackElement> best;
  const std::size_t n = std::min<std::size_t>(registered.size(), 12);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto xyz = Triangulate(state, {registered[i], registered[j]});
      if (!xyz) continue;
      std::vector<TrackElement> fit = Fitting(state, registered, *xyz, o.max_error_px);
      if (fit.size() > best.size()) best = std::move(fit);
    }
  }
  return best.size() >= 2 && Accept(state, track, best, o);
}

int TriangulateFrame(MapState& state, FrameId frame, const TriangulationOptions& o) {
  int created = 0;
  for (const int track : state.TrackSet().elements.empty() ? std::vector<int>{}
                                                            : state.TracksOfFrame(frame)) {
    if (!state.PointOf(track)) {
      created += TriangulateTrack(state, track, o) ? 1 : 0;
      continue;
    }
    MapPoint& point = state.MutablePoint(track);
    for (const TrackElement& e : state.TrackSet().elements[track]) {
      if (state.Slot(e.image_id).frame_id != frame) continue;
      if (state.ReprojectionError(e, point.xyz) <= o.max_error_px) point.observations.push_back(e);
    }
  }
  return created;
}

int RetriangulateAll(MapState& state, const TriangulationOptions& o) {
  int created = 0;
  for (int t = 0; t < static_cast<int>(state.TrackSet().elements.size()); ++t) {
    if (!state.PointOf(t)) created += TriangulateTrack(state, t, o) ? 1 : 0;
  }
  return created;
}

int FilterPoints(MapState& state, const TriangulationOptions& o, const std::set<FrameId>& frames) {
  int removed = 0;
  const auto filter = [&](int t) {
    if (!state.PointOf(t)) return;
    MapPoint& point = state.MutablePoint(t);
    const std::size_t before = point.observations.size();
    point.observations = Fitting(state, point.observations, point.xyz, o.max_error_px);
    removed += static_cast<int>(before - point.observations.size());
    if (point.observations.size() < 2 ||
        !HasAngle(state, point.observations, point.xyz, o.min_angle_deg)) {
      removed += static_cast<int>(point.observations.size());
      state.RemovePoint(t);
    }
  };
  if (frames.empty()) {
    for (int t = 0; t < static_cast<int>(state.TrackSet().elements.size()); ++t) filter(t);
  } else {
    std::set<int> tracks;
    for (const FrameId f : frames) {
      for (const int t : state.TracksOfFrame(f)) tracks.insert(t);
    }
    for (const int t : tracks) filter(t);
  }
  return removed;
}

}  // namespace benthic
