#pragma once
// The residuals of bundle adjustment, as Ceres auto-differentiated functors.
//
// A camera's intrinsics are one block of kIntrinsicsSize numbers in FULL_OPENCV's order
// (fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6, COLMAP's pixel convention); PINHOLE and OPENCV cameras
// have the coefficients they lack at zero, which gives exactly their projection. Rotations are
// Eigen quaternions (x y z w in memory, ceres::EigenQuaternionManifold).
//
//   RigReprojection: a 2D point of a rig's sensor; the camera is
//     cam_from_world = sensor_from_rig * rig_from_world
//   Reprojection: the same with sensor_from_rig the identity (the left camera, or mono)
//   SelfCalibratedReprojection, SelfCalibratedRigReprojection: the same for a self-calibrated
//     camera, whose free parameters are a block of kSelfCalibrationSize numbers (f cx cy k1 k2
//     p1 p2;
//     fy = f * the camera's fy / fx, which stays), the camera's other coefficients constants
// All return (projected - observed) in pixels, times a weight: 1 / the observation's standard
// deviation in pixels (bundle adjustment's BundleOptions::scale_sigma_px; 1 by default).
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "benthic/camera/camera.h"

namespace benthic {

inline constexpr int kIntrinsicsSize = 12;

// A camera's parameters padded to the FULL_OPENCV block, and back.
std::array<double, kIntrinsicsSize> IntrinsicsBlock(const Camera& camera);
void SetFromIntrinsicsBlock(const std::array<double, kIntrinsicsSize>& block, Camera& camera);

// A self-calibrated camera's free parameters, in this order (docs/sfm.md, "Self-calibration").
inline constexpr int kSelfCalibrationSize = 7;  // f cx cy k1 k2 p1 p2
enum SelfCalibrationParameter { kFocal = 0, kCx = 1, kCy = 2, kK1 = 3, kK2 = 4, kP1 = 5, kP2 = 6 };

// The free parameters of an intrinsics block (f = fx), and back (fy = f * the block's fy / fx).
std::array<double, kSelfCalibrationSize> SelfCalibrationBlock(
    const std::array<double, kIntrinsicsSize>& intrinsics);
void SetFromSelfCalibrationBlock(const std::array<double, kSelfCalibrationSize>& block,
                                 std::array<double, kIntrinsicsSize>& intrinsics);

// OpenCV's rational distortion model, as camera.h's ImageFromCamera, for any scalar type.
// The intrinsics may be a constant (double) block while the point is differentiated.
template <typename T, typename K>
Eigen::Matrix<T, 2, 1> ProjectWithIntrinsics(const K* k, const Eigen::Matrix<T, 3, 1>& p) {
  const T x = p.x() / p.z(), y = p.y() / p.z();
  const T r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const T radial = (T(1) + k[4] * r2 + k[5] * r4 + k[8] * r6) /
                   (T(1) + k[9] * r2 + k[10] * r4 + k[11] * r6);
  const T xd = x * radial + T(2) * k[6] * x * y + k[7] * (r2 + T(2) * x * x);
  const T yd = y * radial + k[6] * (r2 + T(2) * y * y) + T(2) * k[7] * x * y;
  return {k[0] * xd + k[2], k[1] * yd + k[3]};
}

// Rotates v by the unit quaternion q stored as Eigen stores it (x y z w): one formula for every
// scalar type, so that automatic and numeric derivatives see the same function. q may be a
// constant (double) quaternion rotating a differentiated vector.
template <typename T, typename Q>
Eigen::Matrix<T, 3, 1> RotateByQuaternion(const Q* q, const Eigen::Matrix<T, 3, 1>& v) {
  const Eigen::Matrix<T, 3, 1> u = Eigen::Matrix<T, 3, 1>(T(q[0]), T(q[1]), T(q[2]));
  const Eigen::Matrix<T, 3, 1> t = T(2) * u.cross(v);
  return v + T(q[3]) * t + u.cross(t);
}

// The pixel of world point `point` in the camera sensor_from_rig * rig_from_world. The intrinsics
// k and the sensor's pose may be constants (double) while the rig pose and point are
// differentiated, or all of one type.
template <typename T, typename K, typename S>
Eigen::Matrix<T, 2, 1> RigPixel(const K* k, const S* sensor_q, const S* sensor_t, const T* rig_q,
                                const T* rig_t, const T* point) {
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> tr(rig_t), x(point);
  const Eigen::Matrix<T, 3, 1> in_rig = RotateByQuaternion(rig_q, Eigen::Matrix<T, 3, 1>(x)) + tr;
  const Eigen::Matrix<T, 3, 1> ts =
      Eigen::Matrix<T, 3, 1>(T(sensor_t[0]), T(sensor_t[1]), T(sensor_t[2]));
  return ProjectWithIntrinsics(k, Eigen::Matrix<T, 3, 1>(RotateByQuaternion(sensor_q, in_rig) + ts));
}

struct Reprojection {
  explicit Reprojection(const Eigen::Vector2d& observed, double weight = 1)
      : observed(observed), weight(weight) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* rig_q, const T* rig_t, const T* point,
                  T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(rig_t), x(point);
    const Eigen::Matrix<T, 3, 1> in_camera = RotateByQuaternion(rig_q, Eigen::Matrix<T, 3, 1>(x)) + t;
    const Eigen::Matrix<T, 2, 1> uv = ProjectWithIntrinsics(intrinsics, in_camera);
    residual[0] = T(weight) * (uv.x() - T(observed.x()));
    residual[1] = T(weight) * (uv.y() - T(observed.y()));
    return true;
  }

  Eigen::Vector2d observed;
  double weight;
};

struct RigReprojection {
  explicit RigReprojection(const Eigen::Vector2d& observed, double weight = 1)
      : observed(observed), weight(weight) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* sensor_q, const T* sensor_t, const T* rig_q,
                  const T* rig_t, const T* point, T* residual) const {
    const Eigen::Matrix<T, 2, 1> uv = RigPixel(intrinsics, sensor_q, sensor_t, rig_q, rig_t, point);
    residual[0] = T(weight) * (uv.x() - T(observed.x()));
    residual[1] = T(weight) * (uv.y() - T(observed.y()));
    return true;
  }

  Eigen::Vector2d observed;
  double weight;
};

// RigReprojection with the intrinsics and sensor_from_rig as constants of the residual: what
// bundle adjustment uses while they are held (the default; and for the left images, whose
// sensor_from_rig is the identity, when only the rig is refined), since automatic
// differentiation would otherwise carry 29 derivatives where 10 (rig pose and point) vary.
struct FixedCameraReprojection {
  FixedCameraReprojection(const std::array<double, kIntrinsicsSize>& intrinsics,
                          const Eigen::Quaterniond& sensor_q, const Eigen::Vector3d& sensor_t,
                          const Eigen::Vector2d& observed, double weight = 1)
      : intrinsics(intrinsics), sensor_q(sensor_q.coeffs()), sensor_t(sensor_t),
        observed(observed), weight(weight) {}

  template <typename T>
  bool operator()(const T* rig_q, const T* rig_t, const T* point, T* residual) const {
    const Eigen::Matrix<T, 2, 1> uv =
        RigPixel(intrinsics.data(), sensor_q.data(), sensor_t.data(), rig_q, rig_t, point);
    residual[0] = T(weight) * (uv.x() - T(observed.x()));
    residual[1] = T(weight) * (uv.y() - T(observed.y()));
    return true;
  }

  std::array<double, kIntrinsicsSize> intrinsics;
  Eigen::Vector4d sensor_q;  // x y z w
  Eigen::Vector3d sensor_t;
  Eigen::Vector2d observed;
  double weight;
};

// RigReprojection with the intrinsics as constants of the residual: what bundle adjustment uses
// for the right images when it refines right_from_left but holds the intrinsics (--refine-rig
// alone): 17 derivatives where RigReprojection carries 29.
struct FixedIntrinsicsRigReprojection {
  FixedIntrinsicsRigReprojection(const std::array<double, kIntrinsicsSize>& intrinsics,
                                 const Eigen::Vector2d& observed, double weight = 1)
      : intrinsics(intrinsics), observed(observed), weight(weight) {}

  template <typename T>
  bool operator()(const T* sensor_q, const T* sensor_t, const T* rig_q, const T* rig_t,
                  const T* point, T* residual) const {
    const Eigen::Matrix<T, 2, 1> uv =
        RigPixel(intrinsics.data(), sensor_q, sensor_t, rig_q, rig_t, point);
    residual[0] = T(weight) * (uv.x() - T(observed.x()));
    residual[1] = T(weight) * (uv.y() - T(observed.y()));
    return true;
  }

  std::array<double, kIntrinsicsSize> intrinsics;
  Eigen::Vector2d observed;
  double weight;
};

// The intrinsics of a self-calibrated camera: `base` (its intrinsics when the adjustment
// started) with f, cx, cy, k1, k2, p1, p2 taken from `free`.
template <typename T>
void SelfCalibratedIntrinsics(const std::array<double, kIntrinsicsSize>& base, const T* free,
                              T* k) {
  for (int i = 0; i < kIntrinsicsSize; ++i) k[i] = T(base[i]);
  k[0] = free[kFocal];
  k[1] = free[kFocal] * (base[1] / base[0]);
  k[2] = free[kCx];
  k[3] = free[kCy];
  k[4] = free[kK1];
  k[5] = free[kK2];
  k[6] = free[kP1];
  k[7] = free[kP2];
}

// FixedCameraReprojection with the camera's free parameters as a block: a self-calibrated
// camera whose sensor_from_rig is held (mono, the left camera, the right one while the rig is).
struct SelfCalibratedReprojection {
  SelfCalibratedReprojection(const std::array<double, kIntrinsicsSize>& intrinsics,
                             const Eigen::Quaterniond& sensor_q, const Eigen::Vector3d& sensor_t,
                             const Eigen::Vector2d& observed, double weight = 1)
      : intrinsics(intrinsics), sensor_q(sensor_q.coeffs()), sensor_t(sensor_t),
        observed(observed), weight(weight) {}

  template <typename T>
  bool operator()(const T* free, const T* rig_q, const T* rig_t, const T* point,
                  T* residual) const {
    T k[kIntrinsicsSize];
    SelfCalibratedIntrinsics(intrinsics, free, k);
    const Eigen::Matrix<T, 2, 1> uv =
        RigPixel(k, sensor_q.data(), sensor_t.data(), rig_q, rig_t, point);
    residual[0] = T(weight) * (uv.x() - T(observed.x()));
    residual[1] = T(weight) * (uv.y() - T(observed.y()));
    return true;
  }

  std::array<double, kIntrinsicsSize> intrinsics;
  Eigen::Vector4d sensor_q;  // x y z w
  Eigen::Vector3d sensor_t;
  Eigen::Vector2d observed;
  double weight;
};

// The same for a right image while right_from_left moves too (--refine-rig).
struct SelfCalibratedRigReprojection {
  SelfCalibratedRigReprojection(const std::array<double, kIntrinsicsSize>& intrinsics,
                                const Eigen::Vector2d& observed, double weight = 1)
      : intrinsics(intrinsics), observed(observed), weight(weight) {}

  template <typename T>
  bool operator()(const T* free, const T* sensor_q, const T* sensor_t, const T* rig_q,
                  const T* rig_t, const T* point, T* residual) const {
    T k[kIntrinsicsSize];
    SelfCalibratedIntrinsics(intrinsics, free, k);
    const Eigen::Matrix<T, 2, 1> uv = RigPixel(k, sensor_q, sensor_t, rig_q, rig_t, point);
    residual[0] = T(weight) * (uv.x() - T(observed.x()));
    residual[1] = T(weight) * (uv.y() - T(observed.y()));
    return true;
  }

  std::array<double, kIntrinsicsSize> intrinsics;
  Eigen::Vector2d observed;
  double weight;
};

// A Gaussian prior on some parameters of a block: (value - prior) / sigma for each index.
struct ParameterPrior {
  ParameterPrior(std::vector<double> prior, std::vector<int> indices, std::vector<double> sigmas)
      : prior(std::move(prior)), indices(std::move(indices)), sigmas(std::move(sigmas)) {}

  template <typename T>
  bool operator()(const T* block, T* residual) const {
    for (std::size_t i = 0; i < indices.size(); ++i) {
      residual[i] = (block[indices[i]] - T(prior[i])) / T(sigmas[i]);
    }
    return true;
  }

  std::vector<double> prior;
  std::vector<int> indices;
  std::vector<double> sigmas;
};

}  // namespace benthic
