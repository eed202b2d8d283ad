#pragma once
// Reading a stereo calibration written by OpenCV's FileStorage (YAML or XML).
//
// Keys (one file, or several whose keys are merged, e.g. OpenCV's sample writes intrinsics.yml
// and extrinsics.yml):
//   K1 or M1, K2 or M2   3x3 camera matrices (OpenCV pixel convention), no skew
//   D1, D2               distortion: 4, 5 or 8 coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]]);
//                        12 or 14 are accepted when the thin-prism/tilt terms are zero
//   R                    3x3 rotation (or a 3-vector in Rodrigues form), right_from_left
//   T                    3-vector translation, right_from_left, in --translation-unit
//   image_width, image_height  (or image_size / imageSize: [width, height]) for both cameras
// Every value is checked: focal lengths from 1/100 to 1000 times the image's longer side, the
// principal point near the image, finite distortion, R a rotation (a Rodrigues vector at most
// 4 pi long), a baseline above 0 and at most 100 m; a bad value throws BadInput naming the file
// and key.
#include <optional>
#include <string>
#include <vector>

#include "benthic/camera/rig.h"

namespace benthic {

// Metres per unit of T: "m" 1, "cm" 0.01, "mm" 0.001, "in" 0.0254 (a chessboard measured in
// inches). Throws BadInput for another unit.
double MetresPerUnit(const std::string& unit);

// The image size to take when the calibration has none (OpenCV's stereoCalibrate does not
// write it; benthic-init gives the first image's): used with a message saying so.
struct ImageSizeFallback {
  int width = 0;
  int height = 0;
  std::string from;  // what gave it, for the message: "left/0000.png"
};

StereoRig ReadStereoCalibration(const std::vector<std::string>& files,
                                const std::string& translation_unit,
                                const std::optional<ImageSizeFallback>& size = {});

// One camera's calibration, for mono projects: the camera matrix under K, K1, M1 or
// camera_matrix, the distortion under D, D1 or distortion_coefficients (the names OpenCV's
// calibration sample writes), and the image size keys above (or `size`).
Camera ReadCameraCalibration(const std::vector<std::string>& files,
                             const std::optional<ImageSizeFallback>& size = {});

// Writes `rig` in the same format (YAML; T in metres, image size keys), atomically.
void WriteStereoCalibration(const StereoRig& rig, const std::string& path);

}  // namespace benthic
