#include "benthic/synth/rig_preset.h"

#include <cmath>

#include "benthic/core/error.h"

namespace benthic {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Camera OpenCvCamera(int width, int height, double f, double cx, double cy,
                    const std::vector<double>& distortion) {
  Eigen::Matrix3d K;
  K << f, 0, cx, 0, f, cy, 0, 0, 1;
  return CameraFromOpenCv(K, distortion, width, height);
}

Rigid3d RightFromLeft(double baseline_m, const Eigen::Vector3d& rotation_deg) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(rotation_deg.z() * kDegree, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(rotation_deg.y() * kDegree, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(rotation_deg.x() * kDegree, Eigen::Vector3d::UnitX());
  // The right camera's centre is baseline_m along the left camera's +x.
  const Eigen::Vector3d right_centre_in_left(baseline_m, 0.002, -0.001);
  return {q, -(q * right_centre_in_left)};
}

RigPreset HighEnd() {
  RigPreset p;
  p.name = "highend";
  // A 2/3" machine-vision camera behind a flat port: f = 1400 px (51 deg across in water).
  p.truth.left = OpenCvCamera(1360, 1024, 1400.0, 683.2, 508.7, {-0.060, 0.045, 1.5e-4, -2.0e-4});
  p.truth.right = OpenCvCamera(1360, 1024, 1403.5, 676.9, 514.1, {-0.055, 0.040, -1.0e-4, 1.2e-4});
  p.truth.right_from_left = RightFromLeft(0.25, {0.15, -0.40, 0.08});
  p.calibration = p.truth;  // a well-calibrated rig
  p.sensor = {12000, 6, 2.2, 0};
  p.light_positions = {{-0.25, 0.0, 0.0}, {0.50, 0.0, 0.0}};
  return p;
}

RigPreset LowCost() {
  RigPreset p;
  p.name = "lowcost";
  // Action cameras (2704x1524 downsampled 4x), wide angle: f = 420 px (77 deg across).
  p.truth.left = OpenCvCamera(676, 381, 420.0, 339.1, 189.2,
                              {-0.270, 0.085, 4.0e-4, -3.0e-4, -0.012});
  p.truth.right = OpenCvCamera(676, 381, 418.2, 336.4, 191.9,
                               {-0.262, 0.079, -2.0e-4, 5.0e-4, -0.010});
  p.truth.right_from_left = RightFromLeft(0.15, {-0.3, 0.6, -0.2});
  p.sensor = {3000, 9, 2.2, 88};
  p.light_positions = {{-0.30, 0.0, 0.0}, {0.45, 0.0, 0.0}};

  // What a real calibration of such a rig gets wrong.
  p.calibration = p.truth;
  auto perturb = [](Camera& c, double focal_factor, double dcx, double dcy) {
    c.params[0] *= focal_factor;
    c.params[1] *= focal_factor;
    c.params[2] += dcx;
    c.params[3] += dcy;
  };
  perturb(p.calibration.left, 1.005, 2.0, -1.5);
  perturb(p.calibration.right, 0.996, -1.8, 2.0);
  p.calibration.left.params[4] *= 1.02;  // k1 2% off
  Rigid3d& rl = p.calibration.right_from_left;
  rl.translation *= 1.01;
  rl.rotation = Eigen::AngleAxisd(0.1 * kDegree, Eigen::Vector3d::UnitY()) * rl.rotation;
  return p;
}

}  // namespace

std::vector<std::string> RigPresetNames() { return {"highend", "lowcost"}; }

Camera ScaleCamera(const Camera& camera, double scale) {
  Camera out = camera;
  out.width = std::max(1, static_cast<int>(std::lround(camera.width * scale)));
  out.height = std::max(1, static_cast<int>(std::lround(camera.height * scale)));
  const double sx = static_cast<double>(out.width) / camera.width;
  const double sy = static_cast<double>(out.height) / camera.height;
  out.params[0] *= sx;
  out.params[1] *= sy;
  out.params[2] *= sx;  // COLMAP convention: pixel edges scale, so the centre scales exactly
  out.params[3] *= sy;
  return out;
}

RigPreset MakeRigPreset(const std::string& name, double scale) {
  if (!(scale > 0 && scale <= kMaxSynthScale)) {
    throw BadInput("--scale must be in (0, 4], got " + std::to_string(scale));
  }
  RigPreset p;
  if (name == "highend") {
    p = HighEnd();
  } else if (name == "lowcost") {
    p = LowCost();
  } else {
    throw BadInput("--rig '" + name + "' is unknown; the rigs are highend, lowcost");
  }
  for (StereoRig* rig : {&p.truth, &p.calibration}) {
    rig->left = ScaleCamera(rig->left, scale);
    rig->right = ScaleCamera(rig->right, scale);
  }
  return p;
}

}  // namespace benthic
