#include "map_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace benthic {

MapState::MapState(const SfmInput& input, const Tracks& tracks)
    : input_(input), tracks_(tracks), points_(tracks.elements.size()) {
  for (const auto& [id, frame] : input.frames) {
    for (std::size_t s = 0; s < frame.sensors.size(); ++s) {
      slot_[frame.sensors[s].image_id] = {id, static_cast<int>(s)};
    }
  }
  for (const auto& [id, camera] : input.cameras) intrinsics[id] = IntrinsicsBlock(camera);
  right_from_left = input.right_from_left;
}

Rigid3d MapState::SensorFromRig(ImageId image) const {
  const ImageSlot& slot = slot_.at(image);
  if (slot.sensor == 0) return Rigid3d();
  return right_from_left.at(input_.frames.at(slot.frame_id).rig_id);
}

Rigid3d MapState::CamFromWorld(ImageId image) const {
  return SensorFromRig(image) * rig_from_world.at(slot_.at(image).frame_id);
}

Camera MapState::CameraOf(ImageId image) const {
  const CameraId id = input_.images.at(image).camera_id;
  Camera camera = input_.cameras.at(id);
  SetFromIntrinsicsBlock(intrinsics.at(id), camera);
  return camera;
}

double MapState::ReprojectionError(const TrackElement& e, const Eigen::Vector3d& xyz) const {
  const Eigen::Vector3d in_camera = CamFromWorld(e.image_id) * xyz;
  if (in_camera.z() <= 1e-9) return std::numeric_limits<double>::infinity();
  const auto& k = intrinsics.at(input_.images.at(e.image_id).camera_id);
  return (ProjectWithIntrinsics(k.data(), in_camera) - Keypoint(e)).norm();
}

void MapState::CountVisible(int track, int delta) {
  std::set<FrameId> frames;
  for (const TrackElement& e : tracks_.elements[track]) frames.insert(slot_.at(e.image_id).frame_id);
  for (const FrameId f : frames) visible_[f] += delta;
}

void MapState::SetPoint(int track, MapPoint point) {
  if (!points_[track]) {
    ++num_points_;
    CountVisible(track, +1);
  }
  points_[track] = std::move(point);
}

void MapState::RemovePoint(int track) {
  if (!points_[track]) return;
  points_[track].reset();
  --num_points_;
  CountVisible(track, -1);
}

int MapState::VisiblePoints(FrameId frame) const {
  const auto it = visible_.find(frame);
  return it == visible_.end() ? 0 : it->second;
}

std::vector<int> MapState::TracksOfFrame(FrameId frame) const {
  std::vector<int> tracks;
  for (const SfmSensor& sensor : input_.frames.at(frame).sensors) {
    for (const int t : tracks_.track_of.at(sensor.image_id)) {
      if (t >= 0) tracks.push_back(t);
    }
  }
  std::sort(tracks.begin(), tracks.end());
  tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
  return tracks;
}

double TriangulationAngle(const Eigen::Vector3d& centre_a, const Eigen::Vector3d& centre_b,
                          const Eigen::Vector3d& xyz) {
  const Eigen::Vector3d a = (centre_a - xyz).normalized(), b = (centre_b - xyz).normalized();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

}  // namespace benthic
