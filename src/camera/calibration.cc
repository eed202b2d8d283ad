#include "benthic/camera/calibration.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <spdlog/spdlog.h>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "calibration_document.h"

namespace benthic {
namespace {

// The most values a calibration matrix node may declare (3 x 3 = 9; D up to 14).
constexpr double kMaxMatrixValues = 16;

// The longest baseline benthic takes for a stereo rig: anything longer is a wrong unit or value.
constexpr double kMaxBaselineM = 100.0;

// The calibration files, opened once; a key is looked up in all of them.
class CalibrationFiles {
 public:
  explicit CalibrationFiles(const std::vector<std::string>& paths) {
    if (paths.empty()) throw BadInput("--calibration is required: the stereo calibration file");
    for (const auto& path : paths) {
      if (!std::filesystem::is_regular_file(path)) {
        throw BadInput(path + ": no such calibration file");
      }
      documents_.push_back(ReadCalibrationDocument(path));
      paths_.push_back(path);
    }
  }

  // The node for the first of `keys` found; throws when it is in two files.
  struct Found {
    CalibrationNode node;
    std::string file;
    std::string key;
  };
  std::optional<Found> Find(const std::vector<std::string>& keys) const {
    std::optional<Found> found;
    for (const auto& key : keys) {
      for (std::size_t i = 0; i < documents_.size(); ++i) {
        const CalibrationNode* node = documents_[i].Member(key);
        if (node == nullptr || node->kind == CalibrationNode::Kind::kNull) continue;
        if (found) {
          throw BadInput(paths_[i] + ": key '" + key + "' is also given in " + found->file +
                         " as '" + found->key + "'; give each value once");
        }
        found = Found{*node, paths_[i], key};
      }
    }
    return found;
  }

  Found Require(const std::vector<std::string>& keys, const std::string& what) const {
    auto found = Find(keys);
    if (!found) {
      std::string names;
      for (const auto& k : keys) names += (names.empty() ? "'" : " or '") + k + "'";
      throw BadInput(Describe() + ": no " + names + " (" + what + ")");
    }
    return *found;
  }

  std::string Describe() const {
    std::string out;
    for (const auto& p : paths_) out += (out.empty() ? "" : ", ") + p;
    return out;
  }

 private:
  std::vector<std::string> paths_;
  std::vector<CalibrationNode> documents_;
};

std::string Where(const CalibrationFiles::Found& f) { return f.file + ": key '" + f.key + "'"; }

// The numbers of a matrix node (!!opencv-matrix: rows, cols, dt, data) or a plain sequence,
// checked finite.
std::vector<double> Numbers(const CalibrationFiles::Found& f) {
  using Kind = CalibrationNode::Kind;
  const auto list = [&](const CalibrationNode& node) {
    std::vector<double> values;
    if (node.kind == Kind::kNumber) return std::vector<double>{node.number};
    if (node.kind != Kind::kSequence) {
      throw BadInput(Where(f) + " is not a matrix or a list of numbers");
    }
    for (const CalibrationNode& item : node.items) {
      if (item.kind != Kind::kNumber) throw BadInput(Where(f) + " holds a non-number");
      values.push_back(item.number);
    }
    return values;
  };
  std::vector<double> values;
  if (f.node.kind == Kind::kText) {
    throw BadInput(Where(f) + " is text ('" + f.node.text + "'), not a number");
  }
  if (f.node.kind == Kind::kMap) {
    // A calibration's matrices have at most 14 values (D with the tilt terms).
    const CalibrationNode* rows = f.node.Member("rows");
    const CalibrationNode* cols = f.node.Member("cols");
    const CalibrationNode* data = f.node.Member("data");
    if (rows == nullptr || cols == nullptr || data == nullptr) {
      throw BadInput(Where(f) + " is not a matrix (an opencv-matrix has rows, cols, dt and "
                     "data) or a list of numbers");
    }
    if (rows->kind != Kind::kNumber || !rows->whole || cols->kind != Kind::kNumber ||
        !cols->whole) {
      throw BadInput(Where(f) + ": a matrix's 'rows' and 'cols' must be whole numbers");
    }
    if (rows->number < 0 || cols->number < 0 || rows->number * cols->number > kMaxMatrixValues) {
      throw BadInput(Where(f) + " declares a " + rows->text + " x " + cols->text +
                     " matrix; a calibration's matrices have at most " +
                     std::to_string(static_cast<int>(kMaxMatrixValues)) + " values");
    }
    values = list(*data);
    if (static_cast<double>(values.size()) != rows->number * cols->number) {
      throw BadInput(Where(f) + " declares a " + rows->text + " x " + cols->text +
                     " matrix but its data holds " + std::to_string(values.size()) + " values");
    }
  } else {
    values = list(f.node);
  }
  for (const double v : values) {
    if (!std::isfinite(v)) throw BadInput(Where(f) + " holds a non-finite value (NaN or inf)");
  }
  return values;
}

Eigen::Matrix3d CameraMatrix(const CalibrationFiles::Found& f) {
  const auto v = Numbers(f);
  if (v.size() != 9) {
    throw BadInput(Where(f) + " must be a 3x3 camera matrix, it has " + std::to_string(v.size()) +
                   " values");
  }
  Eigen::Matrix3d K;
  K << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  if (!(K(0, 0) > 0) || !(K(1, 1) > 0)) {
    throw BadInput(Where(f) + ": the focal lengths fx = " + std::to_string(K(0, 0)) +
                   ", fy = " + std::to_string(K(1, 1)) + " must be positive");
  }
  if (K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || std::abs(K(2, 2) - 1) > 1e-9) {
    throw BadInput(Where(f) + ": the last row must be [0 0 1] and K(1,0) zero");
  }
  if (std::abs(K(0, 1)) > 1e-9 * K(0, 0)) {
    throw BadInput(Where(f) + ": skew K(0,1) = " + std::to_string(K(0, 1)) +
                   " is not supported (OpenCV's calibration leaves it 0)");
  }
  return K;
}

// A camera matrix whose values are finite but cannot be a camera's: a focal length outside
// [1/100, 1000] of the image's longer side (1e-300 and 1e300 passed), a principal point far
// outside the image.
Eigen::Matrix3d CameraMatrixFor(const CalibrationFiles::Found& f, int width, int height) {
  const Eigen::Matrix3d K = CameraMatrix(f);
  const double side = std::max(width, height);
  for (const double focal : {K(0, 0), K(1, 1)}) {
    if (focal < side / 100 || focal > side * 1000) {
      throw BadInput(Where(f) + ": a focal length of " + std::to_string(focal) + " pixels for a " +
                     std::to_string(width) + " x " + std::to_string(height) + " image is not a "
                     "camera's (expected " + std::to_string(side / 100) + " to " +
                     std::to_string(side * 1000) + "): check the matrix and the image size");
    }
  }
  if (std::abs(K(0, 2) - width / 2.0) > 2 * width || std::abs(K(1, 2) - height / 2.0) > 2 * height) {
    throw BadInput(Where(f) + ": the principal point (" + std::to_string(K(0, 2)) + ", " +
                   std::to_string(K(1, 2)) + ") lies far outside the " + std::to_string(width) +
                   " x " + std::to_string(height) + " image");
  }
  return K;
}

std::vector<double> Distortion(const CalibrationFiles::Found& f) {
  auto v = Numbers(f);
  const auto n = v.size();
  if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    throw BadInput(Where(f) + " has " + std::to_string(n) +
                   " coefficients; OpenCV's model has 4, 5, 8, 12 or 14");
  }
  for (std::size_t i = 8; i < n; ++i) {
    if (v[i] != 0) {
      throw BadInput(Where(f) + ": thin-prism / tilt coefficients (index 8 and up) are not "
                     "supported; recalibrate without CALIB_THIN_PRISM_MODEL / CALIB_TILTED_MODEL");
    }
  }
  v.resize(std::min<std::size_t>(n, 8));
  return v;
}

Eigen::Matrix3d Rotation(const CalibrationFiles::Found& f) {
  const auto v = Numbers(f);
  Eigen::Matrix3d R;
  if (v.size() == 3) {
    // A Rodrigues vector's length is the angle in radians: 1e300 gave NaN, stored by SQLite as
    // NULL (an internal error).
    const double angle = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(angle <= 4 * M_PI)) {
      throw BadInput(Where(f) + ": a Rodrigues vector of length " + std::to_string(angle) +
                     " (radians) is not a rotation's: at most 4 pi");
    }
    cv::Matx33d m;
    cv::Rodrigues(cv::Vec3d(v[0], v[1], v[2]), m);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = m(r, c);
  } else if (v.size() == 9) {
    R << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  } else {
    throw BadInput(Where(f) + " must be a 3x3 rotation matrix or a Rodrigues 3-vector, it has " +
                   std::to_string(v.size()) + " values");
  }
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(orthogonality <= 1e-5) || !(R.determinant() > 0)) {
    throw BadInput(Where(f) + " is not a rotation (R^T R differs from I by " +
                   std::to_string(orthogonality) + ", det " + std::to_string(R.determinant()) +
                   ")");
  }
  return R;
}

int PositiveInt(const CalibrationFiles::Found& f, double value) {
  if (!(value >= 1) || value != std::floor(value) || value > 1e6) {
    throw BadInput(Where(f) + " must be a positive whole number of pixels");
  }
  return static_cast<int>(value);
}

std::pair<int, int> ImageSize(const CalibrationFiles& files,
                              const std::optional<ImageSizeFallback>& fallback) {
  if (auto size = files.Find({"image_size", "imageSize"})) {
    const auto v = Numbers(*size);
    if (v.size() != 2) throw BadInput(Where(*size) + " must be [width, height]");
    return {PositiveInt(*size, v[0]), PositiveInt(*size, v[1])};
  }
  if (fallback && !files.Find({"image_width"}) && !files.Find({"image_height"})) {
    spdlog::info("{}: no image size; taking {} x {} from the images ({})", files.Describe(),
                 fallback->width, fallback->height, fallback->from);
    return {fallback->width, fallback->height};
  }
  const auto w = files.Require({"image_width"}, "the image size: image_width and image_height, "
                                                "or image_size: [width, height]");
  const auto h = files.Require({"image_height"}, "the image height in pixels");
  const auto wv = Numbers(w), hv = Numbers(h);
  if (wv.size() != 1) throw BadInput(Where(w) + " must be one number");
  if (hv.size() != 1) throw BadInput(Where(h) + " must be one number");
  return {PositiveInt(w, wv[0]), PositiveInt(h, hv[0])};
}

}  // namespace

double MetresPerUnit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "in") return 0.0254;
  throw BadInput("--translation-unit is '" + unit + "'; it must be m, cm, mm or in");
}

StereoRig ReadStereoCalibration(const std::vector<std::string>& paths,
                                const std::string& translation_unit,
                                const std::optional<ImageSizeFallback>& size) {
  const double scale = MetresPerUnit(translation_unit);
  const CalibrationFiles files(paths);
  const auto [width, height] = ImageSize(files, size);

  const auto k1 = files.Require({"K1", "M1"}, "the left camera matrix");
  const auto k2 = files.Require({"K2", "M2"}, "the right camera matrix");
  const auto d1 = files.Require({"D1"}, "the left distortion coefficients");
  const auto d2 = files.Require({"D2"}, "the right distortion coefficients");
  const auto r = files.Require({"R"}, "the rotation right_from_left");
  const auto t = files.Require({"T"}, "the translation right_from_left");

  StereoRig rig;
  rig.left = CameraFromOpenCv(CameraMatrixFor(k1, width, height), Distortion(d1), width, height);
  rig.right = CameraFromOpenCv(CameraMatrixFor(k2, width, height), Distortion(d2), width, height);
  const Eigen::Matrix3d R = Rotation(r);
  const auto tv = Numbers(t);
  if (tv.size() != 3) {
    throw BadInput(Where(t) + " must be a 3-vector, it has " + std::to_string(tv.size()) +
                   " values");
  }
  rig.right_from_left.rotation = Eigen::Quaterniond(R).normalized();
  rig.right_from_left.translation = Eigen::Vector3d(tv[0], tv[1], tv[2]) * scale;
  const double baseline = rig.BaselineM();
  if (!(baseline > 0)) {
    throw BadInput(Where(t) + ": the baseline is zero; a stereo rig needs two separate cameras "
                   "(use --images for a mono project)");
  }
  if (!(baseline <= kMaxBaselineM)) {  // T = 1e300 stored an infinite baseline
    throw BadInput(Where(t) + ": a baseline of " + std::to_string(baseline) + " m is not a "
                   "stereo rig's (at most " + std::to_string(kMaxBaselineM) + " m): check T and "
                   "--translation-unit");
  }
  if (baseline > 5.0) {
    spdlog::warn("{}: the baseline is {:.3f} m; if T is in millimetres or centimetres, pass "
                 "--translation-unit mm or cm", t.file, baseline);
  }
  return rig;
}

Camera ReadCameraCalibration(const std::vector<std::string>& paths,
                             const std::optional<ImageSizeFallback>& size) {
  const CalibrationFiles files(paths);
  const auto [width, height] = ImageSize(files, size);
  const auto k = files.Require({"K", "K1", "M1", "camera_matrix"}, "the camera matrix");
  const auto d = files.Require({"D", "D1", "distortion_coefficients"},
                               "the distortion coefficients");
  return CameraFromOpenCv(CameraMatrixFor(k, width, height), Distortion(d), width, height);
}

void WriteStereoCalibration(const StereoRig& rig, const std::string& path) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "image_width" << rig.left.width << "image_height" << rig.left.height;
  const auto write_camera = [&](const std::string& k, const std::string& d, const Camera& cam) {
    const Eigen::Matrix3d K = OpenCvCameraMatrix(cam);
    cv::Mat Kmat(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Kmat.at<double>(r, c) = K(r, c);
    fs << k << Kmat << d << cv::Mat(OpenCvDistortion(cam), true).reshape(1, 1);
  };
  write_camera("K1", "D1", rig.left);
  write_camera("K2", "D2", rig.right);
  const Eigen::Matrix3d R = rig.right_from_left.rotation.toRotationMatrix();
  cv::Mat Rmat(3, 3, CV_64F), Tmat(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) Rmat.at<double>(r, c) = R(r, c);
    Tmat.at<double>(r) = rig.right_from_left.translation[r];
  }
  fs << "R" << Rmat << "T" << Tmat;
  WriteFileAtomic(path, fs.releaseAndGetString());
}

}  // namespace benthic
