#pragma once
// Camera intrinsics in COLMAP's models and pixel convention.
//
// Parameters are stored exactly as COLMAP stores them (database params blob, cameras.txt):
//   PINHOLE      (id 1): fx fy cx cy
//   OPENCV       (id 4): fx fy cx cy k1 k2 p1 p2
//   FULL_OPENCV  (id 6): fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6
// with COLMAP's pixel convention: the centre of the top-left pixel is (0.5, 0.5). OpenCV puts
// it at (0, 0); the conversion between the two lives only in OpenCvFromColmapPixel() and its
// inverse (cx_colmap = cx_opencv + 0.5).
//
// The distortion is OpenCV's rational model. A new model (e.g. a flat-port refractive camera)
// is added as another CameraModel with its own parameters and its own cases in the projection
// functions below; callers only use ImageFromCamera / CameraRayFromImage.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "benthic/core/database.h"

namespace benthic {

enum class CameraModel : int { kPinhole = 1, kOpenCv = 4, kFullOpenCv = 6 };

std::string CameraModelName(CameraModel model);  // "PINHOLE", "OPENCV", "FULL_OPENCV"
int CameraModelParamCount(CameraModel model);

inline constexpr double kColmapPixelOffset = 0.5;  // colmap = opencv + 0.5
inline Eigen::Vector2d ColmapFromOpenCvPixel(const Eigen::Vector2d& p) {
  return p.array() + kColmapPixelOffset;
}
inline Eigen::Vector2d OpenCvFromColmapPixel(const Eigen::Vector2d& p) {
  return p.array() - kColmapPixelOffset;
}

struct Camera {
  CameraId camera_id;
  CameraModel model = CameraModel::kOpenCv;
  int width = 0;
  int height = 0;
  std::vector<double> params;  // COLMAP order and pixel convention

  double Fx() const { return params[0]; }
  double Fy() const { return params[1]; }
  double Cx() const { return params[2]; }
  double Cy() const { return params[3]; }
};

// From OpenCV's camera matrix K (3x3, row-major) and distortion (k1 k2 p1 p2 [k3 [k4 k5 k6]]):
// OPENCV when k3..k6 are zero, FULL_OPENCV otherwise.
Camera CameraFromOpenCv(const Eigen::Matrix3d& K, const std::vector<double>& distortion,
                        int width, int height);
// OpenCV's K (principal point in OpenCV's convention) and its 8 distortion coefficients.
Eigen::Matrix3d OpenCvCameraMatrix(const Camera& camera);
std::vector<double> OpenCvDistortion(const Camera& camera);

// Projects a point in camera coordinates (z > 0) to pixel coordinates (COLMAP convention).
Eigen::Vector2d ImageFromCamera(const Camera& camera, const Eigen::Vector3d& point_in_camera);
// The ray (z = 1) through a pixel (COLMAP convention): inverts ImageFromCamera's distortion by
// Gauss-Newton iteration to 1e-12 in normalised coordinates.
Eigen::Vector3d CameraRayFromImage(const Camera& camera, const Eigen::Vector2d& pixel);

CameraRow ToCameraRow(const Camera& camera);
// Throws BadInput naming `source` for an unknown model or a wrong number of parameters.
Camera FromCameraRow(const CameraRow& row, const std::string& source);

}  // namespace benthic
