#pragma once
// A calibrated stereo rig: two cameras and the fixed transform between them. The rig frame is
// the left camera, so left_from_rig is the identity and right_from_rig = right_from_left
// (OpenCV stereoCalibrate's R, T: X_right = R * X_left + T).
#include <map>

#include "benthic/camera/camera.h"
#include "benthic/camera/rigid3d.h"

namespace benthic {

struct StereoRig {
  Camera left;
  Camera right;
  Rigid3d right_from_left;

  // Distance between the two camera centres, metres.
  double BaselineM() const { return right_from_left.translation.norm(); }
};

// The two rows of rig_cameras for a rig (roles "left" and "right").
RigCameraRow ToRigCameraRow(RigId rig_id, CameraId camera_id, const std::string& role,
                            const Rigid3d& sensor_from_rig);
Rigid3d SensorFromRig(const RigCameraRow& row);

// Every rig of a project database with its two cameras; BadInput naming the database when a
// rig lacks a camera or a camera row is malformed.
std::map<RigId, StereoRig> ReadStereoRigs(const Database& db);

}  // namespace benthic
