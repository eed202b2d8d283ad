#include "benthic/core/intrinsics_source.h"

namespace benthic {

const char* IntrinsicsSourceName(IntrinsicsSource source) {
  switch (source) {
    case IntrinsicsSource::kCalibration: return "calibration";
    case IntrinsicsSource::kExif: return "exif";
    case IntrinsicsSource::kDefault: return "default";
  }
  return "default";
}

std::string IntrinsicsMetaKey(CameraId camera) {
  return "intrinsics." + std::to_string(camera.value);
}

void SetIntrinsicsSource(Database& db, CameraId camera, IntrinsicsSource source) {
  db.SetMeta(IntrinsicsMetaKey(camera), IntrinsicsSourceName(source));
}

bool IntrinsicsAreGuessed(const Database& db, const CameraRow& camera) {
  const std::optional<std::string> source = db.Meta(IntrinsicsMetaKey(camera.camera_id));
  if (!source) return !camera.prior_focal_length;
  return *source != IntrinsicsSourceName(IntrinsicsSource::kCalibration);
}

}  // namespace benthic
