#pragma once
// What structure from motion starts from: the cameras, each image's keypoints, the frames
// (the unit that gets one pose) and the verified matches between images, read from a project
// database (matches that benthic-match or colmap verified: two_view_geometries' inliers).
//
// Stereo mode: a frame is a stereo frame; its sensors are the left image (sensor_from_rig the
// identity: the rig frame is the left camera) and the right image (sensor_from_rig =
// right_from_left, held as calibrated). Mono mode: every image is a frame of its own, with one
// sensor, and the rig calibration is not used.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/camera.h"
#include "benthic/camera/rigid3d.h"
#include "benthic/core/database.h"
#include "benthic/core/ids.h"

namespace benthic {

struct SfmSensor {
  ImageId image_id;
  Rigid3d sensor_from_rig;  // identity for the left (or only) image
};

struct SfmFrame {
  FrameId frame_id;
  RigId rig_id;                    // invalid in mono mode
  std::vector<SfmSensor> sensors;  // left first; one sensor in mono mode
};

struct SfmImage {
  ImageId image_id;
  CameraId camera_id;
  FrameId frame_id;
  std::string name;
  std::vector<Eigen::Vector2d> keypoints;  // pixels, COLMAP convention
  std::vector<float> scales;               // each keypoint's scale, pixels (1 without a shape)
};

struct SfmPair {
  ImageId a, b;
  FeatureMatches matches;           // (index in a's keypoints, index in b's)
  std::optional<Rigid3d> b_from_a;  // the verified relative pose, when calibrated
};

struct SfmInput {
  bool stereo = false;
  std::map<CameraId, Camera> cameras;
  std::set<CameraId> guessed;  // cameras whose intrinsics are guesses: self-calibrated
  std::map<ImageId, SfmImage> images;
  std::map<FrameId, SfmFrame> frames;
  std::map<RigId, Rigid3d> right_from_left;  // stereo: each rig's calibration
  std::vector<SfmPair> pairs;
};

struct CorrespondenceOptions {
  int min_inliers = 15;  // pairs with fewer verified matches are left out
};

// Reads the input of `mode` ("stereo" or "mono") from a project database. Images without
// keypoints are left out. A camera is guessed when core/intrinsics_source.h says so. BadInput naming the database when stereo is asked of a project
// without rigs.
SfmInput ReadSfmInput(const Database& db, bool stereo, const CorrespondenceOptions& options);

}  // namespace benthic
