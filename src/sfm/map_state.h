#pragma once
// The state of one growing model, shared by the mapper's steps (registration, triangulation,
// bundle adjustment, filtering). Internal to the sfm module.
#include <array>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "benthic/camera/camera.h"
#include "benthic/sfm/correspondences.h"
#include "benthic/sfm/cost_functions.h"
#include "benthic/sfm/tracks.h"

namespace benthic {

struct MapPoint {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  std::vector<TrackElement> observations;  // the track's elements in registered images that fit
};

// Where an image sits in its frame.
struct ImageSlot {
  FrameId frame_id;
  int sensor = 0;  // 0: left (or mono), 1: right
};

class MapState {
 public:
  MapState(const SfmInput& input, const Tracks& tracks);

  const SfmInput& Input() const { return input_; }
  const Tracks& TrackSet() const { return tracks_; }

  // Frames.
  bool IsRegistered(FrameId frame) const { return rig_from_world.count(frame) > 0; }
  bool IsRegistered(ImageId image) const { return IsRegistered(slot_.at(image).frame_id); }
  const ImageSlot& Slot(ImageId image) const { return slot_.at(image); }
  // sensor_from_rig of an image: the identity for the left image, the rig's right_from_left.
  Rigid3d SensorFromRig(ImageId image) const;
  Rigid3d CamFromWorld(ImageId image) const;
  Camera CameraOf(ImageId image) const;
  const Eigen::Vector2d& Keypoint(const TrackElement& e) const {
    return input_.images.at(e.image_id).keypoints[e.point2d_idx];
  }
  double KeypointScale(const TrackElement& e) const {
    const auto& scales = input_.images.at(e.image_id).scales;
    return e.point2d_idx < scales.size() ? scales[e.point2d_idx] : 1.0;
  }
  // The reprojection error (pixels) of `xyz` in the element's image; +inf behind the camera.
  double ReprojectionError(const TrackElement& e, const Eigen::Vector3d& xyz) const;

  // Points, one per track at most.
  const std::optional<MapPoint>& PointOf(int track) const { return points_[track]; }
  MapPoint& MutablePoint(int track) { return *points_[track]; }
  void SetPoint(int track, MapPoint point);
  void RemovePoint(int track);
  int NumPoints() const { return num_points_; }
  // Tracks with a point that have an element in `frame`'s images: 2D-3D correspondences when
  // the frame is not registered yet.
  int VisiblePoints(FrameId frame) const;
  // The tracks of a frame's images' keypoints (with or without a point).
  std::vector<int> TracksOfFrame(FrameId frame) const;

  std::map<FrameId, Rigid3d> rig_from_world;                         // registered frames
  std::map<CameraId, std::array<double, kIntrinsicsSize>> intrinsics;  // per camera
  std::map<RigId, Rigid3d> right_from_left;                          // per rig (stereo)
  FrameId gauge_frame;  // held fixed in every bundle adjustment
  FrameId scale_frame;  // mono: one coordinate of its translation is held (the scale)
  int scale_axis = 0;

 private:
  void CountVisible(int track, int delta);

  const SfmInput& input_;
  const Tracks& tracks_;
  std::map<ImageId, ImageSlot> slot_;
  std::vector<std::optional<MapPoint>> points_;
  std::map<FrameId, int> visible_;
  int num_points_ = 0;
};

// The triangulation angle (radians) between the rays from two camera centres to `xyz`.
double TriangulationAngle(const Eigen::Vector3d& centre_a, const Eigen::Vector3d& centre_b,
                          const Eigen::Vector3d& xyz);

}  // namespace benthic
