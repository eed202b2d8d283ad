#pragma once
// Where a camera's intrinsics came from, as benthic_meta records it (`intrinsics.<camera_id>`):
// a calibration file (trusted), or a guess made by benthic-init without one (from EXIF, or the
// default 1.2 x the larger side; init/default_camera.h), which benthic-sfm self-calibrates.
#include <string>

#include "benthic/core/database.h"

namespace benthic {

enum class IntrinsicsSource {
  kCalibration,  // a calibration file: trusted (benthic-sfm holds it, or refines it with priors)
  kExif,         // a guess from the EXIF focal length
  kDefault,      // a guess: 1.2 x the larger image side
};

// "calibration", "exif" or "default": the value of benthic_meta's intrinsics.<camera_id>.
const char* IntrinsicsSourceName(IntrinsicsSource source);

// The key of a camera's entry in benthic_meta: "intrinsics.<camera_id>".
std::string IntrinsicsMetaKey(CameraId camera);

// Records where `camera`'s intrinsics came from.
void SetIntrinsicsSource(Database& db, CameraId camera, IntrinsicsSource source);

// True when the camera's intrinsics are a guess: its benthic_meta row says exif or default, or,
// for a camera without one (a database COLMAP made, a project from before the row), its
// prior_focal_length is 0 (COLMAP's mark of a guessed focal length).
bool IntrinsicsAreGuessed(const Database& db, const CameraRow& camera);

}  // namespace benthic
