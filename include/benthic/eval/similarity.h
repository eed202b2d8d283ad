#pragma once
// A similarity transform named by what it maps: `b_from_a` maps points in frame a to frame b,
// x_b = scale * rotation * x_a + translation. A rigid transform has scale 1.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace benthic {

struct Sim3d {
  double scale = 1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d operator*(const Eigen::Vector3d& x) const {
    return scale * (rotation * x) + translation;
  }
  // c_from_a = c_from_b * b_from_a
  Sim3d operator*(const Sim3d& b_from_a) const;
  Sim3d Inverse() const;
  Eigen::Matrix4d Matrix() const;
  // The rotation angle in degrees.
  double RotationDegrees() const;
};

// The similarity of a 4x4 matrix whose upper-left block is scale * rotation and whose last row
// is 0 0 0 1; throws BadInput naming `what` otherwise (a shear, a reflection, a projection).
Sim3d SimFromMatrix(const Eigen::Matrix4d& matrix, const std::string& what);

}  // namespace benthic
