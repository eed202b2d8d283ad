#pragma once
// A sparse reconstruction: the cameras, the registered images with their poses and 2D points,
// the 3D points with their tracks, and (stereo) the frames with their rig poses.
//
// Conventions (COLMAP's): cam_from_world maps world points into the camera; 2D points are in
// pixels with the centre of the top-left pixel at (0.5, 0.5); a 2D point's index is its
// keypoint's row in the database. A frame's rig frame is its left camera, so the left image's
// cam_from_world equals the frame's rig_from_world and the right image's is
// right_from_left * rig_from_world.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/camera.h"
#include "benthic/camera/rigid3d.h"
#include "benthic/core/ids.h"

namespace benthic {

// One observation of a 3D point: a 2D point of a registered image.
struct TrackElement {
  ImageId image_id;
  std::uint32_t point2d_idx = 0;
  friend bool operator==(const TrackElement&, const TrackElement&) = default;
};

struct Point3D {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // world, metres in stereo mode
  std::array<std::uint8_t, 3> rgb{128, 128, 128};
  double error = 0;                                // mean reprojection error, pixels
  std::vector<TrackElement> track;
};

struct ModelImage {
  ImageId image_id;
  CameraId camera_id;
  std::string name;  // relative to the project's image root, '/'-separated
  Rigid3d cam_from_world;
  std::vector<Eigen::Vector2d> points2d;  // every keypoint, pixels (COLMAP convention)
  std::vector<Point3DId> point3d_ids;     // per 2D point; invalid (-1) when not triangulated
};

// The rig of a stereo model: right_from_left as calibrated (or as refined).
struct ModelRig {
  RigId rig_id;
  CameraId left_camera_id;
  CameraId right_camera_id;
  Rigid3d right_from_left;
};

// A registered stereo frame: its two images share one rig pose.
struct ModelFrame {
  FrameId frame_id;
  RigId rig_id;
  ImageId left_image_id;
  ImageId right_image_id;
  Rigid3d rig_from_world;
};

struct Reconstruction {
  std::map<CameraId, Camera> cameras;
  std::map<ImageId, ModelImage> images;  // registered images only
  std::map<Point3DId, Point3D> points;
  std::map<RigId, ModelRig> rigs;        // empty for a mono model
  std::map<FrameId, ModelFrame> frames;  // registered stereo frames; empty for a mono model
};

// A camera's centre in world coordinates.
inline Eigen::Vector3d CentreOf(const Rigid3d& cam_from_world) {
  return -(cam_from_world.rotation.conjugate() * cam_from_world.translation);
}

}  // namespace benthic
