#include "benthic/camera/rig.h"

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

}  // namespace benthic
