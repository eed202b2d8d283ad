#pragma once
// Camera rigs for synthetic surveys, after the two rigs of the tank study (numbers in
// configs/synth/rigs.md):
//   highend  machine-vision stereo pair, 1360x1024, mild distortion, PNG, low noise; the
//            calibration it hands the pipeline is the true one
//   lowcost  action-camera pair downsampled 4x to 676x381, wide angle with strong radial
//            distortion, JPEG, more noise; the calibration it hands the pipeline is off by
//            calibration-sized errors (focal 0.5%, principal point 2 px, baseline 1%, 0.1 deg)
#include <string>
#include <vector>

#include "benthic/camera/rig.h"

namespace benthic {

struct SensorModel {
  double full_well_e = 12000;  // electrons at a signal of 1.0 (photon noise: sqrt of electrons)
  double read_noise_e = 6;     // electrons, Gaussian
  double gamma = 2.2;          // camera response: value = signal^(1/gamma)
  int jpeg_quality = 0;        // 0: PNG output; otherwise JPEG at this quality
};

struct RigPreset {
  std::string name;
  StereoRig truth;        // renders the images (gt/true_calibration.yaml)
  StereoRig calibration;  // what the pipeline is given (calibration.yaml)
  SensorModel sensor;
  // Lights on the camera frame, in rig coordinates (the left camera's frame), pointing along +z.
  std::vector<Eigen::Vector3d> light_positions;
  double light_beam_exponent = 5.0;  // intensity falls off as cos^n off the light's axis
};

std::vector<std::string> RigPresetNames();
constexpr double kMaxSynthScale = 4;  // the largest scale (5440 x 4096 highend)
// `scale` shrinks the images (sizes and intrinsics) for quick tests, or enlarges them; throws
// BadInput for an unknown name or a scale outside (0, kMaxSynthScale].
RigPreset MakeRigPreset(const std::string& name, double scale);

// The same camera for images `scale` times the size (focal lengths and principal point scale
// with the image; COLMAP's pixel convention makes this exact).
Camera ScaleCamera(const Camera& camera, double scale);

}  // namespace benthic
