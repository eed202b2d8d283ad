#include "benthic/eval/similarity.h"

#include <cmath>
#include <sstream>

#include "benthic/core/error.h"

namespace benthic {

Sim3d Sim3d::operator*(const Sim3d& b_from_a) const {
  Sim3d c_from_a;
  c_from_a.scale = scale * b_from_a.scale;
  c_from_a.rotation = rotation * b_from_a.rotation;
  c_from_a.translation = scale * (rotation * b_from_a.translation) + translation;
  return c_from_a;
}

Sim3d Sim3d::Inverse() const {
  Sim3d inverse;
  inverse.scale = 1 / scale;
  inverse.rotation = rotation.transpose();
  inverse.translation = -(inverse.rotation * translation) / scale;
  return inverse;
}

Eigen::Matrix4d Sim3d::Matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

double Sim3d::RotationDegrees() const {
  return Eigen::AngleAxisd(rotation).angle() * 180 / M_PI;
}

Sim3d SimFromMatrix(const Eigen::Matrix4d& m, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    std::ostringstream text;
    text << m;
    throw BadInput(what + ": the 4x4 matrix is not a similarity (" + why + "):\n" + text.str());
  };
  if (!m.allFinite()) fail("it has a non-finite entry");
  if (m.row(3).head<3>().norm() > 1e-9 || std::abs(m(3, 3) - 1) > 1e-9) {
    fail("its last row must be 0 0 0 1");
  }
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  const double det = a.determinant();
  if (det <= 0) fail("its 3x3 block must have a positive determinant: no reflection");
  Sim3d s;
  s.scale = std::cbrt(det);
  const Eigen::Matrix3d r = a / s.scale;
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-5) {
    fail("its 3x3 block must be a scaled rotation");
  }
  // Project onto the nearest rotation, so that a matrix printed with few digits still works.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  s.rotation = svd.matrixU() * svd.matrixV().transpose();
  s.translation = m.topRightCorner<3, 1>();
  return s;
}

}  // namespace benthic
