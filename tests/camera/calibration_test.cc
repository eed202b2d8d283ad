#include "benthic/camera/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;
using testing::WriteTextFile;

// A stereo calibration as OpenCV's stereoCalibrate would give it (OpenCV pixel convention).
struct Calibration {
  cv::Matx33d K1{700.1, 0, 319.6, 0, 701.2, 239.4, 0, 0, 1};
  cv::Matx33d K2{705.3, 0, 322.8, 0, 704.9, 236.1, 0, 0, 1};
  std::vector<double> D1{-0.21, 0.061, 0.0012, -0.0021, 0};
  std::vector<double> D2{-0.19, 0.052, -0.0008, 0.0011, 0.013};
  cv::Matx33d R = Rotation(0.01, -0.02, 0.005);
  cv::Vec3d T{-0.12, 0.0015, 0.0005};
  int width = 640;
  int height = 480;

  static cv::Matx33d Rotation(double x, double y, double z) {
    cv::Matx33d m;
    cv::Rodrigues(cv::Vec3d(x, y, z), m);
    return m;
  }
};

using Writer = std::function<void(cv::FileStorage&)>;

void WriteStorage(const std::string& path, const Writer& write) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  ASSERT_TRUE(fs.isOpened()) << path;
  write(fs);
}

// Writes every key of `c`; `k1` and `k2` name the camera matrices (K1/K2 or M1/M2).
void WriteCalibration(const std::string& path, const Calibration& c, const std::string& k1 = "K1",
                      const std::string& k2 = "K2") {
  WriteStorage(path, [&](cv::FileStorage& fs) {
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << k1 << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1).t();
    fs << k2 << cv::Mat(c.K2) << "D2" << cv::Mat(c.D2).t();
    fs << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  });
}

double MaxDifference(const Eigen::Matrix3d& a, const cv::Matx33d& b) {
  double d = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a(r, c) - b(r, c)));
  return d;
}

void ExpectCamera(const Camera& camera, const cv::Matx33d& K, const std::vector<double>& D,
                  int width, int height) {
  EXPECT_EQ(camera.width, width);
  EXPECT_EQ(camera.height, height);
  EXPECT_DOUBLE_EQ(camera.Fx(), K(0, 0));
  EXPECT_DOUBLE_EQ(camera.Fy(), K(1, 1));
  EXPECT_DOUBLE_EQ(camera.Cx(), K(0, 2) + 0.5);  // COLMAP's convention
  EXPECT_DOUBLE_EQ(camera.Cy(), K(1, 2) + 0.5);
  std::vector<double> d(8, 0.0);
  std::copy(D.begin(), D.end(), d.begin());
  EXPECT_EQ(OpenCvDistortion(camera), d);
  const bool rational = d[4] != 0 || d[5] != 0 || d[6] != 0 || d[7] != 0;
  EXPECT_EQ(camera.model, rational ? CameraModel::kFullOpenCv : CameraModel::kOpenCv);
}

void ExpectRig(const StereoRig& rig, const Calibration& c, double metres_per_unit = 1.0) {
  ExpectCamera(rig.left, c.K1, c.D1, c.width, c.height);
  ExpectCamera(rig.right, c.K2, c.D2, c.width, c.height);
  EXPECT_LT(MaxDifference(rig.right_from_left.rotation.toRotationMatrix(), c.R), 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(rig.right_from_left.translation[i], c.T[i] * metres_per_unit, 1e-15);
  }
  EXPECT_NEAR(rig.BaselineM(), cv::norm(c.T) * metres_per_unit, 1e-15);
}

// The message of the BadInput that reading `files` throws.
std::string ReadError(const std::vector<std::string>& files, const std::string& unit = "m") {
  try {
    ReadStereoCalibration(files, unit);
  } catch (const BadInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "no BadInput reading " << (files.empty() ? "" : files[0]);
  return "";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

TEST(ReadStereoCalibration, Yaml) {
  ScratchDir dir;
  const Calibration c;
  WriteCalibration(dir / "stereo.yml", c);
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "m"), c);
}

TEST(ReadStereoCalibration, Xml) {
  ScratchDir dir;
  const Calibration c;
  WriteCalibration(dir / "stereo.xml", c);
  ExpectRig(ReadStereoCalibration({dir / "stereo.xml"}, "m"), c);
}

TEST(ReadStereoCalibration, MNaming) {
  ScratchDir dir;
  const Calibration c;
  WriteCalibration(dir / "stereo.yml", c, "M1", "M2");
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "m"), c);
}

TEST(ReadStereoCalibration, ImageSizeAsPair) {
  ScratchDir dir;
  Calibration c;
  c.width = 1282;
  c.height = 1110;
  WriteStorage(dir / "stereo.yml", [&](cv::FileStorage& fs) {
    fs << "image_size"
       << "[" << c.width << c.height << "]";
    fs << "K1" << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1) << "K2" << cv::Mat(c.K2) << "D2"
       << cv::Mat(c.D2) << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  });
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "m"), c);
}

TEST(ReadStereoCalibration, TwoFilesMerged) {
  ScratchDir dir;
  const Calibration c;
  WriteStorage(dir / "intrinsics.yml", [&](cv::FileStorage& fs) {
    fs << "M1" << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1) << "M2" << cv::Mat(c.K2) << "D2"
       << cv::Mat(c.D2);
  });
  WriteStorage(dir / "extrinsics.yml", [&](cv::FileStorage& fs) {
    fs << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T) << "image_width" << c.width << "image_height"
       << c.height;
  });
  ExpectRig(ReadStereoCalibration({dir / "intrinsics.yml", dir / "extrinsics.yml"}, "m"), c);
  ExpectRig(ReadStereoCalibration({dir / "extrinsics.yml", dir / "intrinsics.yml"}, "m"), c);
}

TEST(ReadStereoCalibration, TranslationUnits) {
  ScratchDir dir;
  Calibration c;
  c.T = {-120.0, 1.5, 0.5};
  WriteCalibration(dir / "stereo.yml", c);
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "mm"), c, 0.001);
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "cm"), c, 0.01);
  EXPECT_NEAR(ReadStereoCalibration({dir / "stereo.yml"}, "mm").BaselineM(), 0.120010416, 1e-9);
  // A chessboard measured in inches.
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "in"), c, 0.0254);
}

TEST(ReadStereoCalibration, RodriguesRotation) {
  ScratchDir dir;
  const Calibration c;
  const cv::Vec3d rvec(0.01, -0.02, 0.005);
  WriteStorage(dir / "stereo.yml", [&](cv::FileStorage& fs) {
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "K1" << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1) << "K2" << cv::Mat(c.K2) << "D2"
       << cv::Mat(c.D2) << "R" << cv::Mat(rvec) << "T" << cv::Mat(c.T);
  });
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "m"), c);
}

TEST(ReadStereoCalibration, PlainYamlSequences) {
  ScratchDir dir;
  Calibration c;
  c.D1 = {-0.21, 0.061, 0.0012, -0.0021};
  c.D2 = {0, 0, 0, 0, 0};
  c.R = Calibration::Rotation(0, 0, 0);
  c.T = {0.1, 0, 0};
  WriteTextFile(dir / "stereo.yml",
                "%YAML:1.0\n"
                "image_width: 640\n"
                "image_height: 480\n"
                "K1: [700.1, 0, 319.6, 0, 701.2, 239.4, 0, 0, 1]\n"
                "D1: [-0.21, 0.061, 0.0012, -0.0021]\n"
                "K2: [705.3, 0, 322.8, 0, 704.9, 236.1, 0, 0, 1]\n"
                "D2: [0, 0, 0, 0, 0]\n"
                "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                "T: [0.1, 0, 0]\n");
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "m"), c);
}

TEST(ReadStereoCalibration, FourteenZeroTiltCoefficientsAccepted) {
  ScratchDir dir;
  Calibration c;
  c.D1 = {-0.21, 0.061, 0.0012, -0.0021, 0.01, 0.001, 0.002, 0.003, 0, 0, 0, 0, 0, 0};
  WriteCalibration(dir / "stereo.yml", c);
  const StereoRig rig = ReadStereoCalibration({dir / "stereo.yml"}, "m");
  EXPECT_EQ(rig.left.model, CameraModel::kFullOpenCv);
  EXPECT_EQ(OpenCvDistortion(rig.left), std::vector<double>(c.D1.begin(), c.D1.begin() + 8));
}

TEST(ReadStereoCalibration, TiltCoefficientIsBadInput) {
  ScratchDir dir;
  Calibration c;
  c.D1 = {-0.21, 0.061, 0.0012, -0.0021, 0, 0, 0, 0, 0, 0, 0, 0, 0.1, 0};
  WriteCalibration(dir / "stereo.yml", c);
  const std::string message = ReadError({dir / "stereo.yml"});
  EXPECT_CONTAINS(message, dir / "stereo.yml");
  EXPECT_CONTAINS(message, "'D1'");
}

TEST(ReadStereoCalibration, MissingFileNamesIt) {
  ScratchDir dir;
  EXPECT_CONTAINS(ReadError({dir / "absent.yml"}), dir / "absent.yml");
}

TEST(ReadStereoCalibration, NoFilesIsBadInput) { EXPECT_CONTAINS(ReadError({}), "--calibration"); }

TEST(ReadStereoCalibration, GarbageFileNamesIt) {
  ScratchDir dir;
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 2654435761u) >> 13);
  for (const char* name : {"garbage.yml", "garbage.xml"}) {
    WriteTextFile(dir / name, garbage);
    EXPECT_CONTAINS(ReadError({dir / name}), dir / name);
  }
}

TEST(ReadStereoCalibration, MissingKeyNamesFileAndKey) {
  ScratchDir dir;
  const Calibration c;
  WriteStorage(dir / "stereo.yml", [&](cv::FileStorage& fs) {
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "K1" << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1) << "D2" << cv::Mat(c.D2) << "R"
       << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  });
  const std::string message = ReadError({dir / "stereo.yml"});
  EXPECT_CONTAINS(message, dir / "stereo.yml");
  EXPECT_CONTAINS(message, "K2");
}

TEST(ReadStereoCalibration, MissingImageSizeIsBadInput) {
  ScratchDir dir;
  const Calibration c;
  WriteStorage(dir / "stereo.yml", [&](cv::FileStorage& fs) {
    fs << "K1" << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1) << "K2" << cv::Mat(c.K2) << "D2"
       << cv::Mat(c.D2) << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  });
  const std::string message = ReadError({dir / "stereo.yml"});
  EXPECT_CONTAINS(message, dir / "stereo.yml");
  EXPECT_CONTAINS(message, "image_width");
  // As OpenCV's stereoCalibrate writes it: the images give the size (benthic-init passes the
  // first image's), for the stereo and the mono reader.
  const ImageSizeFallback size{c.width, c.height, "left/0000.png"};
  ExpectRig(ReadStereoCalibration({dir / "stereo.yml"}, "m", size), c);
  EXPECT_EQ(ReadCameraCalibration({dir / "stereo.yml"}, size).width, c.width);
}

TEST(ReadStereoCalibration, NonPositiveFocalLengthIsBadInput) {
  ScratchDir dir;
  for (const double fx : {0.0, -700.0}) {
    Calibration c;
    c.K2(0, 0) = fx;
    WriteCalibration(dir / "stereo.yml", c);
    const std::string message = ReadError({dir / "stereo.yml"});
    EXPECT_CONTAINS(message, dir / "stereo.yml");
    EXPECT_CONTAINS(message, "'K2'");
  }
}

TEST(ReadStereoCalibration, SkewIsBadInput) {
  ScratchDir dir;
  Calibration c;
  c.K1(0, 1) = 2.0;
  WriteCalibration(dir / "stereo.yml", c);
  EXPECT_CONTAINS(ReadError({dir / "stereo.yml"}), "'K1'");
}

TEST(ReadStereoCalibration, NanDistortionIsBadInput) {
  ScratchDir dir;
  const std::string path = dir / "stereo.yml";
  WriteTextFile(path,
                "%YAML:1.0\n"
                "image_width: 640\n"
                "image_height: 480\n"
                "K1: [700.1, 0, 319.6, 0, 701.2, 239.4, 0, 0, 1]\n"
                "D1: [-0.21, .nan, 0.0012, -0.0021]\n"
                "K2: [705.3, 0, 322.8, 0, 704.9, 236.1, 0, 0, 1]\n"
                "D2: [0, 0, 0, 0]\n"
                "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                "T: [0.1, 0, 0]\n");
  const std::string message = ReadError({path});
  EXPECT_CONTAINS(message, path);
  EXPECT_CONTAINS(message, "'D1'");
}

TEST(ReadStereoCalibration, NanInAMatrixIsBadInput) {
  ScratchDir dir;
  Calibration c;
  c.D1[1] = std::nan("");
  WriteCalibration(dir / "stereo.yml", c);
  const std::string message = ReadError({dir / "stereo.yml"});
  EXPECT_CONTAINS(message, dir / "stereo.yml");
  EXPECT_CONTAINS(message, "'D1'");
}

TEST(ReadStereoCalibration, NonRotationIsBadInput) {
  ScratchDir dir;
  Calibration scaled;
  scaled.R = scaled.R * 2.0;
  Calibration reflected;
  reflected.R = cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1);
  Calibration sheared;
  sheared.R(0, 1) += 0.01;
  for (const Calibration& c : {scaled, reflected, sheared}) {
    WriteCalibration(dir / "stereo.yml", c);
    const std::string message = ReadError({dir / "stereo.yml"});
    EXPECT_CONTAINS(message, dir / "stereo.yml");
    EXPECT_CONTAINS(message, "'R'");
  }
}

TEST(ReadStereoCalibration, ZeroTranslationIsBadInput) {
  ScratchDir dir;
  Calibration c;
  c.T = {0, 0, 0};
  WriteCalibration(dir / "stereo.yml", c);
  const std::string message = ReadError({dir / "stereo.yml"});
  EXPECT_CONTAINS(message, dir / "stereo.yml");
  EXPECT_CONTAINS(message, "'T'");
}

// Finite but absurd values (the issue's): a Rodrigues vector of 1e300 (NaN, then an internal
// SQLite error), T = 1e300 (an infinite baseline stored), focal lengths of 1e-300 and 1e300;
// each refused naming the file and the key.
TEST(ReadStereoCalibration, AbsurdFiniteValuesAreBadInput) {
  ScratchDir dir;
  const std::string path = dir / "stereo.yml";
  const std::string head = "%YAML:1.0\nimage_width: 640\nimage_height: 480\n";
  const std::string k = "K1: [700, 0, 320, 0, 700, 240, 0, 0, 1]\nD1: [0, 0, 0, 0]\n"
                        "K2: [700, 0, 320, 0, 700, 240, 0, 0, 1]\nD2: [0, 0, 0, 0]\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + k + "R: [1e300, 0, 0]\nT: [0.1, 0, 0]\n", "'R'"},
      {head + k + "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nT: [1e300, 0, 0]\n", "'T'"},
      {head + k + "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nT: [1e300, 1e300, 1e300]\n", "'T'"},
      {head + "K1: [1e-300, 0, 320, 0, 1e-300, 240, 0, 0, 1]\nD1: [0, 0, 0, 0]\n" + k.substr(k.find("K2")) +
           "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nT: [0.1, 0, 0]\n", "'K1'"},
      {head + k.substr(0, k.find("K2")) + "K2: [1e300, 0, 320, 0, 1e300, 240, 0, 0, 1]\nD2: [0, 0, 0, 0]\n" +
           "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nT: [0.1, 0, 0]\n", "'K2'"},
      {head + "K1: [700, 0, 1e9, 0, 700, 240, 0, 0, 1]\nD1: [0, 0, 0, 0]\n" + k.substr(k.find("K2")) +
           "R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\nT: [0.1, 0, 0]\n", "principal point"},
  };
  for (const auto& [text, needle] : cases) {
    WriteTextFile(path, text);
    const std::string message = ReadError({path});
    EXPECT_CONTAINS(message, path);
    EXPECT_CONTAINS(message, needle);
  }
  // A long but real rig, and a rotation given as a Rodrigues vector of 6 radians, still read.
  WriteTextFile(path, head + k + "R: [0, 6, 0]\nT: [20, 0, 0]\n");
  EXPECT_NEAR(ReadStereoCalibration({path}, "m").BaselineM(), 20, 1e-12);
}

TEST(ReadStereoCalibration, SixDistortionCoefficientsIsBadInput) {
  ScratchDir dir;
  Calibration c;
  c.D1 = {-0.21, 0.061, 0.0012, -0.0021, 0.01, 0.002};
  WriteCalibration(dir / "stereo.yml", c);
  const std::string message = ReadError({dir / "stereo.yml"});
  EXPECT_CONTAINS(message, dir / "stereo.yml");
  EXPECT_CONTAINS(message, "'D1'");
}

TEST(ReadStereoCalibration, KeyInTwoFilesIsBadInput) {
  ScratchDir dir;
  const Calibration c;
  WriteCalibration(dir / "a.yml", c);
  WriteStorage(dir / "b.yml", [&](cv::FileStorage& fs) { fs << "T" << cv::Mat(c.T); });
  const std::string message = ReadError({dir / "a.yml", dir / "b.yml"});
  EXPECT_CONTAINS(message, dir / "a.yml");
  EXPECT_CONTAINS(message, dir / "b.yml");
  EXPECT_CONTAINS(message, "'T'");
}

TEST(ReadStereoCalibration, UnknownUnitIsBadInput) {
  ScratchDir dir;
  WriteCalibration(dir / "stereo.yml", Calibration());
  EXPECT_CONTAINS(ReadError({dir / "stereo.yml"}, "inch"), "inch");
  EXPECT_THROW(MetresPerUnit("M"), BadInput);
  EXPECT_EQ(MetresPerUnit("m"), 1.0);
  EXPECT_EQ(MetresPerUnit("cm"), 0.01);
  EXPECT_EQ(MetresPerUnit("mm"), 0.001);
}

TEST(WriteStereoCalibration, RoundTrip) {
  ScratchDir dir;
  const Calibration c;
  WriteCalibration(dir / "in.yml", c);
  const StereoRig rig = ReadStereoCalibration({dir / "in.yml"}, "m");
  WriteStereoCalibration(rig, dir / "out.yml");
  const StereoRig back = ReadStereoCalibration({dir / "out.yml"}, "m");
  for (const auto& [a, b] : {std::pair{&rig.left, &back.left}, {&rig.right, &back.right}}) {
    EXPECT_EQ(b->model, a->model);
    EXPECT_EQ(b->width, a->width);
    EXPECT_EQ(b->height, a->height);
    ASSERT_EQ(b->params.size(), a->params.size());
    for (std::size_t i = 0; i < a->params.size(); ++i) {
      EXPECT_NEAR(b->params[i], a->params[i], 1e-12 * std::max(1.0, std::abs(a->params[i])));
    }
  }
  EXPECT_LT(back.right_from_left.rotation.angularDistance(rig.right_from_left.rotation), 1e-12);
  EXPECT_LT((back.right_from_left.translation - rig.right_from_left.translation).norm(), 1e-15);
  ExpectRig(back, c);
}

TEST(ReadCameraCalibration, OpenCvSampleNaming) {
  ScratchDir dir;
  const Calibration c;
  WriteStorage(dir / "camera.yml", [&](cv::FileStorage& fs) {
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "camera_matrix" << cv::Mat(c.K2) << "distortion_coefficients" << cv::Mat(c.D2);
  });
  ExpectCamera(ReadCameraCalibration({dir / "camera.yml"}), c.K2, c.D2, c.width, c.height);
}

TEST(ReadCameraCalibration, KAndDNaming) {
  ScratchDir dir;
  const Calibration c;
  WriteStorage(dir / "camera.xml", [&](cv::FileStorage& fs) {
    fs << "image_size"
       << "[" << c.width << c.height << "]";
    fs << "K" << cv::Mat(c.K1) << "D" << cv::Mat(c.D1);
  });
  ExpectCamera(ReadCameraCalibration({dir / "camera.xml"}), c.K1, c.D1, c.width, c.height);
}

TEST(ReadCameraCalibration, MissingDistortionNamesTheKeys) {
  ScratchDir dir;
  const Calibration c;
  WriteStorage(dir / "camera.yml", [&](cv::FileStorage& fs) {
    fs << "image_width" << c.width << "image_height" << c.height << "camera_matrix"
       << cv::Mat(c.K1);
  });
  try {
    ReadCameraCalibration({dir / "camera.yml"});
    FAIL() << "no BadInput";
  } catch (const BadInput& e) {
    EXPECT_CONTAINS(e.what(), dir / "camera.yml");
    EXPECT_CONTAINS(e.what(), "distortion_coefficients");
  }
}

TEST(ReadCameraCalibration, OpenCvSampleResult) {
  BENTHIC_REQUIRE_SHARED_DATA(dir, "stereo-calib-opencv");
  // left_intrinsics.yml is the output of OpenCV's calibration sample.
  const Camera camera = ReadCameraCalibration({dir + "/left_intrinsics.yml"});
  EXPECT_EQ(camera.width, 640);
  EXPECT_EQ(camera.height, 480);
  EXPECT_EQ(camera.model, CameraModel::kFullOpenCv);  // k3 is non-zero
  EXPECT_DOUBLE_EQ(camera.Fx(), 5.3591573396163199e+02);
  EXPECT_DOUBLE_EQ(camera.Cx(), 3.4228315473308373e+02 + 0.5);
  EXPECT_DOUBLE_EQ(camera.Cy(), 2.3557082909788173e+02 + 0.5);
  EXPECT_DOUBLE_EQ(camera.params[8], 2.3839153080878486e-01);
}

TEST(ReadStereoCalibration, OpenCvSampleIntrinsicsAloneLackExtrinsics) {
  BENTHIC_REQUIRE_SHARED_DATA(dir, "stereo-calib-opencv");
  // intrinsics.yml holds M1 D1 M2 D2 of OpenCV's stereo_calib sample; no R, T or image size.
  const std::string message = ReadError({dir + "/intrinsics.yml"});
  EXPECT_CONTAINS(message, dir + "/intrinsics.yml");
}

TEST(ReadStereoCalibration, TheDocumentedExampleInConfigsReads) {
  const StereoRig rig = ReadStereoCalibration(
      {std::string(BENTHIC_SOURCE_DIR) + "/configs/calibration/stereo-example.yaml"}, "m");
  EXPECT_EQ(rig.left.width, 1360);
  EXPECT_EQ(rig.left.height, 1024);
  EXPECT_DOUBLE_EQ(rig.left.Fx(), 1650.0);
  EXPECT_DOUBLE_EQ(rig.left.Cx(), 680.0);  // OpenCV's 679.5 + 0.5
  EXPECT_DOUBLE_EQ(rig.BaselineM(), 0.12);
}

// A YAML file whose top level is a list, not a mapping (found by fuzz/calibration_fuzz.cc: an
// OpenCV assertion escaped as a raw cv::Exception): BadInput naming the file.
TEST(ReadStereoCalibration, TopLevelThatIsNotAMappingIsBadInput) {
  ScratchDir dir;
  WriteTextFile(dir / "list.yml", "%YAML:1.0\n---\n- 1\n- 2\n");
  for (const auto& read : std::vector<std::function<void()>>{
           [&] { ReadStereoCalibration({dir / "list.yml"}, "m"); },
           [&] { ReadCameraCalibration({dir / "list.yml"}); }}) {
    const std::string message = testing::BadInputMessage(read);
    EXPECT_NE(message.find(dir / "list.yml"), std::string::npos) << message;
    EXPECT_NE(message.find("top level is not a mapping"), std::string::npos) << message;
  }
}

// A matrix that declares a size OpenCV would allocate before reading its data (found by
// fuzz/calibration_fuzz.cc: "rows: M23" asked for 48 GB): BadInput naming the file and key.
TEST(ReadStereoCalibration, MatrixDeclaringAHugeOrNonNumericSizeIsBadInput) {
  ScratchDir dir;
  const std::string data = "   dt: d\n   data: [ 700, 0, 320, 0, 700, 240, 0, 0, 1 ]\n";
  const std::pair<std::string, std::string> cases[] = {
      {"rows: M23\n   cols: 3\n", "'rows' and 'cols' must be whole numbers"},
      {"rows: 100000\n   cols: 100000\n", "declares a 100000 x 100000 matrix"},
      {"rows: -3\n   cols: 3\n", "declares a -3 x 3 matrix"}};
  for (const auto& [size, why] : cases) {
    WriteTextFile(dir / "huge.yml",
                  "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                  "D1: [ 0, 0, 0, 0 ]\nK1: !!opencv-matrix\n   " + size + data);
    const std::string message =
        testing::BadInputMessage([&] { ReadCameraCalibration({dir / "huge.yml"}); });
    EXPECT_NE(message.find(dir / "huge.yml: key 'K1'"), std::string::npos) << size << message;
    EXPECT_NE(message.find(why), std::string::npos) << size << message;
  }
}

// Files that crashed OpenCV 4.6's parsers or hung them (found by fuzz/calibration_fuzz.cc): one
// ending at a key's colon (std::length_error out of the YAML parser), an XML declaration cut short
// and one holding NUL bytes (null reads in the XML parser), and well-formed YAML on which the
// YAML parser loops for ever; one that hung yaml-cpp's LoadAll. benthic reads calibration files
// without OpenCV's parser: each is BadInput naming the file and where it is wrong, or read.
TEST(ReadStereoCalibration, FilesThatCrashedOpenCvsParsersAreBadInput) {
  ScratchDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"%YAML:1.0\n   t:d\n   :", "cut.yml: line 3, column 4: not well-formed YAML"},
      {"<?xml version=", "cut.yml: line 1: not well-formed XML"},
      {std::string("<?xml v=\0\0\0\"_'d\"Y\n", 18), "cut.yml: byte 8 is 0x00, a control character"},
      {",?xml v=\"5 type_id=\"YA", "cut.yml: holds more than one YAML document"},
      {"%YAML:1.\n s:1\next-\n", "cut.yml: not an OpenCV calibration file: its top level is not a mapping"}};
  for (const auto& [text, why] : cases) {
    WriteTextFile(dir / "cut.yml", text);
    for (const auto& read : std::vector<std::function<void()>>{
             [&] { ReadStereoCalibration({dir / "cut.yml"}, "m"); },
             [&] { ReadCameraCalibration({dir / "cut.yml"}); }}) {
      const std::string message = testing::BadInputMessage(read);
      EXPECT_NE(message.find(dir / why), std::string::npos) << message;
    }
  }
}

// benthic's reader takes what OpenCV writes: a rig written by OpenCV as YAML, XML and JSON reads
// back to the same values (its sample's files: OpenCvSampleResult above).
TEST(ReadStereoCalibration, FilesOpenCvWritesAreRead) {
  ScratchDir dir;
  const cv::Matx33d k(700, 0, 319.5, 0, 710, 239.5, 0, 0, 1);
  const cv::Matx<double, 1, 5> d(0.01, -0.02, 0, 0, 0.001);
  const cv::Matx33d r = cv::Matx33d::eye();
  const cv::Vec3d t(-0.12, 0, 0);
  for (const std::string ext : {".yml", ".xml", ".json"}) {
    {
      cv::FileStorage fs(dir / ("rig" + ext), cv::FileStorage::WRITE);
      fs << "image_width" << 640 << "image_height" << 480 << "K1" << cv::Mat(k) << "D1"
         << cv::Mat(d) << "K2" << cv::Mat(k) << "D2" << cv::Mat(d) << "R" << cv::Mat(r) << "T"
         << cv::Mat(t);
    }
    const StereoRig rig = ReadStereoCalibration({dir / ("rig" + ext)}, "m");
    EXPECT_EQ(rig.left.width, 640) << ext;
    EXPECT_DOUBLE_EQ(rig.right.Fy(), 710.0) << ext;
    EXPECT_NEAR(rig.BaselineM(), 0.12, 1e-12) << ext;
  }
}

// OpenCV's XML as people write it by hand: a list as text (image_size), a list of "_" items,
// a matrix's data over several lines, a comment. And a matrix whose data does not hold rows x
// cols values, which OpenCV's parser would have taken as a matrix of another size.
TEST(ReadCameraCalibration, HandWrittenXml) {
  ScratchDir dir;
  WriteTextFile(dir / "cam.xml",
                "<?xml version=\"1.0\"?>\n<opencv_storage>\n<!-- a hand-made file -->\n"
                "<image_size>640 480</image_size>\n"
                "<K type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>d</dt>\n"
                "  <data>\n    700. 0. 320.\n    0. 700. 240.\n    0. 0. 1.</data></K>\n"
                "<D><_>0.01</_><_>0</_><_>0</_><_>0</_><_>0</_></D>\n</opencv_storage>\n");
  const Camera camera = ReadCameraCalibration({dir / "cam.xml"});
  EXPECT_EQ(camera.width, 640);
  EXPECT_EQ(camera.height, 480);
  EXPECT_DOUBLE_EQ(camera.Fx(), 700.0);
  EXPECT_DOUBLE_EQ(camera.Cx(), 320.5);
  EXPECT_DOUBLE_EQ(camera.params[4], 0.01);
  WriteTextFile(dir / "short.yml",
                "%YAML:1.0\nimage_width: 640\nimage_height: 480\nD: [ 0, 0, 0, 0 ]\n"
                "K: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 700, 0, 320 ]\n");
  EXPECT_NE(testing::BadInputMessage([&] { ReadCameraCalibration({dir / "short.yml"}); })
                .find(dir / "short.yml: key 'K' declares a 3 x 3 matrix but its data holds 3 values"),
            std::string::npos);
}

// YAML aliases that stand for 10^8 values in a few lines ("billion laughs"): refused once the
// values read pass 100 000, before they fill the memory.
TEST(ReadCameraCalibration, AliasesThatMultiplyValuesAreBadInput) {
  ScratchDir dir;
  std::string text = "%YAML:1.0\na0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 8; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + prev;
    for (int j = 1; j < 10; ++j) text += ", " + prev;
    text += "]\n";
  }
  WriteTextFile(dir / "laughs.yml", text);
  EXPECT_NE(testing::BadInputMessage([&] { ReadCameraCalibration({dir / "laughs.yml"}); })
                .find(dir / "laughs.yml: holds more than 100000 values"),
            std::string::npos);
}

// XML nested deeper than 32 elements is refused before PropertyTree's parser, which recurses per
// element, sees it (a million levels would overflow the stack). Nothing hides the depth: text
// that looks like a tag's end, a comment holding an apostrophe (which opened a "quote" in the
// first version of the count) or holding closing tags; a DOCTYPE is refused.
TEST(ReadCameraCalibration, DeepXmlIsBadInput) {
  ScratchDir dir;
  std::string deep;
  for (int i = 0; i < 1000000; ++i) deep += "<a x=\">\">/>";
  const std::string head = "<?xml version=\"1.0\"?>\n<opencv_storage>";
  const std::pair<std::string, std::string> cases[] = {
      {head + deep, "nested more than 32 levels deep"},
      {head + "<!-- the camera's -->" + deep, "nested more than 32 levels deep"},
      {head + "<!-- > </a></a></a></a></a></a></a></a> -->" + deep,
       "nested more than 32 levels deep"},
      {"<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY e \"e\">]>\n<opencv_storage/>",
       "an XML DOCTYPE or other <! declaration is not OpenCV's XML"}};
  for (const auto& [text, why] : cases) {
    WriteTextFile(dir / "deep.xml", text);
    const std::string message =
        testing::BadInputMessage([&] { ReadCameraCalibration({dir / "deep.xml"}); });
    EXPECT_NE(message.find(dir / ("deep.xml: " + why)), std::string::npos) << message;
  }
}

// OpenCV writes NaN and infinity as .Nan and .Inf and reads them in any case: they are numbers,
// refused as non-finite, not text.
TEST(ReadCameraCalibration, OpenCvsNanIsANonFiniteNumber) {
  ScratchDir dir;
  for (const std::string value : {".Nan", "-.Inf", ".NAN", "+.inf"}) {
    WriteTextFile(dir / "nan.yml", "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
                                   "K: [700, 0, 320, 0, 700, 240, 0, 0, 1]\nD: [" + value +
                                       ", 0, 0, 0]\n");
    const std::string message =
        testing::BadInputMessage([&] { ReadCameraCalibration({dir / "nan.yml"}); });
    EXPECT_NE(message.find("key 'D' holds a non-finite value"), std::string::npos)
        << value << ": " << message;
  }
}

// A key given twice in one file (a corrected K appended to a hand-edited file) is refused, as a
// key given in two files is: reading either value would be silently wrong half the time.
TEST(ReadCameraCalibration, KeyGivenTwiceInOneFileIsBadInput) {
  ScratchDir dir;
  const std::string k = "[700, 0, 320, 0, 700, 240, 0, 0, 1]";
  WriteTextFile(dir / "twice.yml", "%YAML:1.0\nimage_width: 640\nimage_height: 480\nK: " + k +
                                       "\nD: [0, 0, 0, 0]\nK: " + k + "\n");
  EXPECT_NE(testing::BadInputMessage([&] { ReadCameraCalibration({dir / "twice.yml"}); })
                .find(dir / "twice.yml: line 6: key 'K' is given twice"),
            std::string::npos);
  WriteTextFile(dir / "twice.xml",
                "<?xml version=\"1.0\"?>\n<opencv_storage><image_width>640</image_width>"
                "<image_width>641</image_width></opencv_storage>\n");
  EXPECT_NE(testing::BadInputMessage([&] { ReadCameraCalibration({dir / "twice.xml"}); })
                .find(dir / "twice.xml: element <image_width> is given twice"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
