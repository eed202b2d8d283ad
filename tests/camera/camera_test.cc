#include "benthic/camera/camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "benthic/core/error.h"

namespace benthic {
namespace {

constexpr double kOpenCvCx = 319.7, kOpenCvCy = 241.3;

Camera MakeCamera(CameraModel model) {
  Camera camera;
  camera.model = model;
  camera.width = 640;
  camera.height = 480;
  camera.params = {800.5, 799.25, kOpenCvCx + 0.5, kOpenCvCy + 0.5};
  if (model != CameraModel::kPinhole) {
    camera.params.insert(camera.params.end(), {-0.21, 0.07, 0.001, -0.0005});
  }
  if (model == CameraModel::kFullOpenCv) {
    camera.params.insert(camera.params.end(), {0.01, 0.002, -0.001, 0.0005});
  }
  return camera;
}

// Points in front of the camera that project inside a 640x480 image.
std::vector<Eigen::Vector3d> GridPoints() {
  std::vector<Eigen::Vector3d> points;
  for (const double z : {0.5, 1.0, 3.0}) {
    for (int i = -4; i <= 4; ++i) {
      for (int j = -3; j <= 3; ++j) points.emplace_back(0.09 * i * z, 0.09 * j * z, z);
    }
  }
  return points;
}

// cv::projectPoints with identity pose: OpenCV's pixel convention.
std::vector<cv::Point2d> OpenCvProject(const Camera& camera,
                                       const std::vector<Eigen::Vector3d>& points) {
  std::vector<cv::Point3d> object;
  for (const auto& p : points) object.emplace_back(p.x(), p.y(), p.z());
  const cv::Matx33d K(camera.Fx(), 0, camera.Cx() - 0.5, 0, camera.Fy(), camera.Cy() - 0.5, 0, 0,
                      1);
  std::vector<double> distortion(camera.params.begin() + 4, camera.params.end());
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, distortion, image);
  return image;
}

void ExpectMatchesOpenCv(CameraModel model) {
  const Camera camera = MakeCamera(model);
  const auto points = GridPoints();
  const auto expected = OpenCvProject(camera, points);
  ASSERT_EQ(expected.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d p = ImageFromCamera(camera, points[i]);
    EXPECT_NEAR(p.x(), expected[i].x + 0.5, 1e-9) << CameraModelName(model) << " point " << i;
    EXPECT_NEAR(p.y(), expected[i].y + 0.5, 1e-9) << CameraModelName(model) << " point " << i;
  }
}

TEST(ImageFromCamera, OpenCvMatchesProjectPoints) { ExpectMatchesOpenCv(CameraModel::kOpenCv); }

TEST(ImageFromCamera, FullOpenCvMatchesProjectPoints) {
  ExpectMatchesOpenCv(CameraModel::kFullOpenCv);
}

TEST(ImageFromCamera, PinholeMatchesProjectPoints) { ExpectMatchesOpenCv(CameraModel::kPinhole); }

TEST(ImageFromCamera, OpticalAxisHitsThePrincipalPoint) {
  const Camera camera = MakeCamera(CameraModel::kFullOpenCv);
  const Eigen::Vector2d p = ImageFromCamera(camera, {0, 0, 2});
  EXPECT_DOUBLE_EQ(p.x(), camera.Cx());
  EXPECT_DOUBLE_EQ(p.y(), camera.Cy());
}

void ExpectRayInverts(CameraModel model) {
  const Camera camera = MakeCamera(model);
  for (const auto& point : GridPoints()) {
    const Eigen::Vector2d pixel = ImageFromCamera(camera, point);
    const Eigen::Vector3d ray = CameraRayFromImage(camera, pixel);
    EXPECT_EQ(ray.z(), 1.0);
    const Eigen::Vector2d back = ImageFromCamera(camera, ray);
    EXPECT_NEAR((back - pixel).norm(), 0, 1e-9)
        << CameraModelName(model) << " " << pixel.transpose();
    EXPECT_NEAR(ray.x(), point.x() / point.z(), 1e-9);
    EXPECT_NEAR(ray.y(), point.y() / point.z(), 1e-9);
  }
}

TEST(CameraRayFromImage, InvertsOpenCv) { ExpectRayInverts(CameraModel::kOpenCv); }
TEST(CameraRayFromImage, InvertsFullOpenCv) { ExpectRayInverts(CameraModel::kFullOpenCv); }
TEST(CameraRayFromImage, InvertsPinhole) { ExpectRayInverts(CameraModel::kPinhole); }

TEST(CameraRayFromImage, ImageCornersRoundTrip) {
  const Camera camera = MakeCamera(CameraModel::kOpenCv);
  for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(0, 0), Eigen::Vector2d(640, 0),
                                       Eigen::Vector2d(0, 480), Eigen::Vector2d(640, 480)}) {
    const Eigen::Vector2d back = ImageFromCamera(camera, CameraRayFromImage(camera, pixel));
    EXPECT_NEAR((back - pixel).norm(), 0, 1e-9) << pixel.transpose();
  }
}

Eigen::Matrix3d SampleK() {
  Eigen::Matrix3d K;
  K << 800.5, 0, kOpenCvCx, 0, 799.25, kOpenCvCy, 0, 0, 1;
  return K;
}

TEST(CameraFromOpenCv, ZeroRationalTermsGiveOpenCv) {
  for (const std::vector<double>& d :
       std::vector<std::vector<double>>{{-0.2, 0.05, 0.001, 0.002},
                                        {-0.2, 0.05, 0.001, 0.002, 0},
                                        {-0.2, 0.05, 0.001, 0.002, 0, 0, 0, 0}}) {
    const Camera camera = CameraFromOpenCv(SampleK(), d, 640, 480);
    EXPECT_EQ(camera.model, CameraModel::kOpenCv) << d.size();
    EXPECT_EQ(camera.params, (std::vector<double>{800.5, 799.25, kOpenCvCx + 0.5, kOpenCvCy + 0.5,
                                                  -0.2, 0.05, 0.001, 0.002}));
    EXPECT_EQ(camera.width, 640);
    EXPECT_EQ(camera.height, 480);
  }
}

TEST(CameraFromOpenCv, AnyRationalTermGivesFullOpenCv) {
  for (int i = 4; i < 8; ++i) {
    std::vector<double> d = {-0.2, 0.05, 0.001, 0.002, 0, 0, 0, 0};
    d[i] = 0.01;
    const Camera camera = CameraFromOpenCv(SampleK(), d, 640, 480);
    ASSERT_EQ(camera.model, CameraModel::kFullOpenCv) << i;
    ASSERT_EQ(camera.params.size(), 12u);
    EXPECT_EQ(camera.params[i + 4], 0.01) << i;
    EXPECT_EQ(OpenCvDistortion(camera), d);
  }
  const Camera five = CameraFromOpenCv(SampleK(), {-0.2, 0.05, 0.001, 0.002, 0.3}, 640, 480);
  EXPECT_EQ(five.model, CameraModel::kFullOpenCv);
  EXPECT_EQ(five.params[8], 0.3);
}

TEST(OpenCvCameraMatrix, UndoesThePrincipalPointShift) {
  const Camera camera = CameraFromOpenCv(SampleK(), {0, 0, 0, 0}, 640, 480);
  EXPECT_DOUBLE_EQ(camera.Cx(), kOpenCvCx + 0.5);
  EXPECT_DOUBLE_EQ(camera.Cy(), kOpenCvCy + 0.5);
  EXPECT_LT((OpenCvCameraMatrix(camera) - SampleK()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(OpenCvDistortion, IsAlwaysEightCoefficients) {
  EXPECT_EQ(OpenCvDistortion(MakeCamera(CameraModel::kPinhole)), std::vector<double>(8, 0.0));
  EXPECT_EQ(OpenCvDistortion(MakeCamera(CameraModel::kOpenCv)),
            (std::vector<double>{-0.21, 0.07, 0.001, -0.0005, 0, 0, 0, 0}));
  EXPECT_EQ(OpenCvDistortion(MakeCamera(CameraModel::kFullOpenCv)),
            (std::vector<double>{-0.21, 0.07, 0.001, -0.0005, 0.01, 0.002, -0.001, 0.0005}));
}

TEST(CameraModel, NamesAndParamCounts) {
  EXPECT_EQ(CameraModelName(CameraModel::kPinhole), "PINHOLE");
  EXPECT_EQ(CameraModelName(CameraModel::kOpenCv), "OPENCV");
  EXPECT_EQ(CameraModelName(CameraModel::kFullOpenCv), "FULL_OPENCV");
  EXPECT_EQ(CameraModelParamCount(CameraModel::kPinhole), 4);
  EXPECT_EQ(CameraModelParamCount(CameraModel::kOpenCv), 8);
  EXPECT_EQ(CameraModelParamCount(CameraModel::kFullOpenCv), 12);
  EXPECT_EQ(static_cast<int>(CameraModel::kOpenCv), 4);
  EXPECT_EQ(static_cast<int>(CameraModel::kFullOpenCv), 6);
}

TEST(CameraRow, RoundTrip) {
  for (const CameraModel model :
       {CameraModel::kPinhole, CameraModel::kOpenCv, CameraModel::kFullOpenCv}) {
    Camera camera = MakeCamera(model);
    camera.camera_id = CameraId(12);
    const CameraRow row = ToCameraRow(camera);
    EXPECT_EQ(row.model_id, static_cast<int>(model));
    EXPECT_TRUE(row.prior_focal_length);
    const Camera back = FromCameraRow(row, "db.db");
    EXPECT_EQ(back.camera_id, CameraId(12));
    EXPECT_EQ(back.model, model);
    EXPECT_EQ(back.width, 640);
    EXPECT_EQ(back.height, 480);
    EXPECT_EQ(back.params, camera.params);
  }
}

std::string FromCameraRowError(const CameraRow& row) {
  try {
    FromCameraRow(row, "/p/database.db");
  } catch (const BadInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "no BadInput for model " << row.model_id;
  return "";
}

TEST(FromCameraRow, UnknownModelIsBadInput) {
  for (const int model_id : {0, 2, 3, 5, 99, -1}) {
    CameraRow row = ToCameraRow(MakeCamera(CameraModel::kOpenCv));
    row.model_id = model_id;
    const std::string message = FromCameraRowError(row);
    EXPECT_NE(message.find("/p/database.db"), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(model_id)), std::string::npos) << message;
  }
}

TEST(FromCameraRow, WrongParamCountIsBadInput) {
  CameraRow row = ToCameraRow(MakeCamera(CameraModel::kOpenCv));
  row.params.pop_back();
  EXPECT_NE(FromCameraRowError(row).find("/p/database.db"), std::string::npos);
  row = ToCameraRow(MakeCamera(CameraModel::kFullOpenCv));
  row.model_id = static_cast<int>(CameraModel::kOpenCv);  // 12 values for an 8-value model
  EXPECT_NE(FromCameraRowError(row).find("12"), std::string::npos);
  row.params.clear();
  FromCameraRowError(row);
}

}  // namespace
}  // namespace benthic
