#include "benthic/camera/camera.h"

#include <Eigen/LU>
#include <array>
#include <cmath>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// The 8 OpenCV distortion coefficients k1 k2 p1 p2 k3 k4 k5 k6 of a camera (zeros where the
// model has fewer), without allocating.
std::array<double, 8> Coefficients(const Camera& camera) {
  std::array<double, 8> d{};
  for (std::size_t i = 4; i < camera.params.size() && i < 12; ++i) d[i - 4] = camera.params[i];
  return d;
}

// OpenCV's distortion of normalised coordinates, and optionally its Jacobian.
Eigen::Vector2d Distort(const std::array<double, 8>& d, const Eigen::Vector2d& xy,
                        Eigen::Matrix2d* jacobian = nullptr) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double num = 1 + d[0] * r2 + d[1] * r4 + d[4] * r6;
  const double den = 1 + d[5] * r2 + d[6] * r4 + d[7] * r6;
  const double radial = num / den;
  if (jacobian) {
    const double dnum = d[0] + 2 * d[1] * r2 + 3 * d[4] * r4;
    const double dden = d[5] + 2 * d[6] * r2 + 3 * d[7] * r4;
    const double dradial = (dnum * den - num * dden) / (den * den);  // d radial / d r2
    const double cross = 2 * x * y * dradial + 2 * d[2] * x + 2 * d[3] * y;
    *jacobian << radial + 2 * x * x * dradial + 2 * d[2] * y + 6 * d[3] * x, cross, cross,
        radial + 2 * y * y * dradial + 6 * d[2] * y + 2 * d[3] * x;
  }
  return {x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
          y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y};
}

}  // namespace

std::string CameraModelName(CameraModel model) {
  switch (model) {
    case CameraModel::kPinhole:
      return "PINHOLE";
    case CameraModel::kOpenCv:
      return "OPENCV";
    case CameraModel::kFullOpenCv:
      return "FULL_OPENCV";
  }
  return "UNKNOWN";
}

int CameraModelParamCount(CameraModel model) {
  switch (model) {
    case CameraModel::kPinhole:
      return 4;
    case CameraModel::kOpenCv:
      return 8;
    case CameraModel::kFullOpenCv:
      return 12;
  }
  return 0;
}

Camera CameraFromOpenCv(const Eigen::Matrix3d& K, const std::vector<double>& distortion,
                        int width, int height) {
  std::vector<double> d(8, 0.0);
  for (std::size_t i = 0; i < distortion.size() && i < d.size(); ++i) d[i] = distortion[i];
  const bool rational = d[4] != 0 || d[5] != 0 || d[6] != 0 || d[7] != 0;
  const Eigen::Vector2d c = ColmapFromOpenCvPixel({K(0, 2), K(1, 2)});
  Camera camera;
  camera.model = rational ? CameraModel::kFullOpenCv : CameraModel::kOpenCv;
  camera.width = width;
  camera.height = height;
  camera.params = {K(0, 0), K(1, 1), c.x(), c.y(), d[0], d[1], d[2], d[3]};
  if (rational) camera.params.insert(camera.params.end(), d.begin() + 4, d.end());
  return camera;
}

Eigen::Matrix3d OpenCvCameraMatrix(const Camera& camera) {
  const Eigen::Vector2d c = OpenCvFromColmapPixel({camera.Cx(), camera.Cy()});
  Eigen::Matrix3d K;
  K << camera.Fx(), 0, c.x(), 0, camera.Fy(), c.y(), 0, 0, 1;
  return K;
}

std::vector<double> OpenCvDistortion(const Camera& camera) {
  const auto d = Coefficients(camera);
  return {d.begin(), d.end()};
}

Eigen::Vector2d ImageFromCamera(const Camera& camera, const Eigen::Vector3d& point_in_camera) {
  const Eigen::Vector2d xy = point_in_camera.head<2>() / point_in_camera.z();
  const Eigen::Vector2d distorted = Distort(Coefficients(camera), xy);
  return {camera.Fx() * distorted.x() + camera.Cx(), camera.Fy() * distorted.y() + camera.Cy()};
}

Eigen::Vector3d CameraRayFromImage(const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d target((pixel.x() - camera.Cx()) / camera.Fx(),
                               (pixel.y() - camera.Cy()) / camera.Fy());
  const auto d = Coefficients(camera);
  Eigen::Vector2d xy = target;
  // Newton's method with the exact Jacobian: a few steps from the distorted point.
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix2d J;
    const Eigen::Vector2d residual = Distort(d, xy, &J) - target;
    if (residual.squaredNorm() < 1e-26) break;
    xy -= J.inverse() * residual;
  }
  return {xy.x(), xy.y(), 1.0};
}

CameraRow ToCameraRow(const Camera& camera) {
  CameraRow row;
  row.camera_id = camera.camera_id;
  row.model_id = static_cast<int>(camera.model);
  row.width = camera.width;
  row.height = camera.height;
  row.params = camera.params;
  row.prior_focal_length = true;  // the focal length comes from a calibration
  return row;
}

Camera FromCameraRow(const CameraRow& row, const std::string& source) {
  Camera camera;
  camera.camera_id = row.camera_id;
  camera.model = static_cast<CameraModel>(row.model_id);
  const int expected = CameraModelParamCount(camera.model);
  if (expected == 0) {
    throw BadInput(source + ": camera " + std::to_string(row.camera_id.value) + " has model id " +
                   std::to_string(row.model_id) +
                   ", which benthic does not support (PINHOLE 1, OPENCV 4, FULL_OPENCV 6)");
  }
  if (static_cast<int>(row.params.size()) != expected) {
    throw BadInput(source + ": camera " + std::to_string(row.camera_id.value) + " (" +
                   CameraModelName(camera.model) + ") has " + std::to_string(row.params.size()) +
                   " parameters, expected " + std::to_string(expected));
  }
  camera.width = row.width;
  camera.height = row.height;
  camera.params = row.params;
  return camera;
}

}  // namespace benthic
