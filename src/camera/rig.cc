#include "benthic/camera/rig.h"

#include "benthic/core/error.h"

namespace benthic {

RigCameraRow ToRigCameraRow(RigId rig_id, CameraId camera_id, const std::string& role,
                            const Rigid3d& sensor_from_rig) {
  RigCameraRow row;
  row.rig_id = rig_id;
  row.camera_id = camera_id;
  row.role = role;
  const Eigen::Quaterniond& q = sensor_from_rig.rotation;
  row.sensor_from_rig_q = {q.w(), q.x(), q.y(), q.z()};
  const Eigen::Vector3d& t = sensor_from_rig.translation;
  row.sensor_from_rig_t = {t.x(), t.y(), t.z()};
  return row;
}

Rigid3d SensorFromRig(const RigCameraRow& row) {
  const auto& q = row.sensor_from_rig_q;
  const auto& t = row.sensor_from_rig_t;
  return {Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(),
          Eigen::Vector3d(t[0], t[1], t[2])};
}

std::map<RigId, StereoRig> ReadStereoRigs(const Database& db) {
  std::map<CameraId, CameraRow> cameras;
  for (const auto& c : db.ReadCameras()) cameras[c.camera_id] = c;
  std::map<RigId, StereoRig> rigs;
  std::map<RigId, int> roles;  // bit 1: left, bit 2: right
  for (const auto& row : db.ReadRigCameras()) {
    const auto camera = cameras.find(row.camera_id);
    if (camera == cameras.end()) {
      throw BadInput(db.Path() + ": rig " + std::to_string(row.rig_id.value) +
                     " refers to camera " + std::to_string(row.camera_id.value) +
                     ", which is not in the cameras table");
    }
    StereoRig& rig = rigs[row.rig_id];
    const std::string source = db.Path() + " (camera " + std::to_string(row.camera_id.value) + ")";
    if (row.role == "left") {
      rig.left = FromCameraRow(camera->second, source);
      roles[row.rig_id] |= 1;
    } else if (row.role == "right") {
      rig.right = FromCameraRow(camera->second, source);
      rig.right_from_left = SensorFromRig(row);
      roles[row.rig_id] |= 2;
    } else {
      throw BadInput(db.Path() + ": rig camera role '" + row.role + "' is neither left nor right");
    }
  }
  for (const auto& [id, bits] : roles) {
    if (bits != 3) {
      throw BadInput(db.Path() + ": rig " + std::to_string(id.value) + " lacks its " +
                     (bits == 1 ? "right" : "left") + " camera");
    }
  }
  return rigs;
}

}  // namespace benthic
