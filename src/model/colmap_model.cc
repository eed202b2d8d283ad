// What COLMAP's text (colmap_text.cc) and binary (colmap_binary.cc) models share: COLMAP's
// camera models, the pose, the checks of the links between the files, and the choice between
// the two formats.
#include "benthic/model/colmap_model.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/model/rig_file.h"
#include "colmap_common.h"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using colmap_detail::kSupportedModels;

struct ColmapModelInfo {
  const char* name;
  int param_count;
};
// COLMAP 3.8's models, indexed by model id (src/base/camera_models.h).
constexpr ColmapModelInfo kColmapModels[] = {{"SIMPLE_PINHOLE", 3},
                                             {"PINHOLE", 4},
                                             {"SIMPLE_RADIAL", 4},
                                             {"RADIAL", 5},
                                             {"OPENCV", 8},
                                             {"OPENCV_FISHEYE", 8},
                                             {"FULL_OPENCV", 12},
                                             {"FOV", 5},
                                             {"SIMPLE_RADIAL_FISHEYE", 4},
                                             {"RADIAL_FISHEYE", 5},
                                             {"THIN_PRISM_FISHEYE", 12}};
constexpr int kSimplePinholeId = 0, kSimpleRadialId = 2, kRadialId = 3;

std::string FileName(const std::string& path) { return fs::path(path).filename().string(); }

// ---- Links ----

using Claimed = std::map<ImageId, std::vector<bool>>;  // 2D points listed by a track

void CheckTrack(const Reconstruction& model, Point3DId id, const Point3D& point,
                const ColmapModelSource& source, Claimed& claimed) {
  const std::string what = source.Point(id) + ": point " + IdText(id) + "'s track ";
  for (const TrackElement& element : point.track) {
    const std::string image = "image " + IdText(element.image_id);
    const std::string point2d = "2D point " + std::to_string(element.point2d_idx) + " of " + image;
    const auto found = model.images.find(element.image_id);
    if (found == model.images.end()) {
      throw BadInput(what + "refers to " + image + ", which is not in " +
                     FileName(source.images_path));
    }
    const std::vector<Point3DId>& ids = found->second.point3d_ids;
    if (element.point2d_idx >= ids.size()) {
      throw BadInput(what + "refers to " + point2d + ", which has " +
                     (ids.empty() ? "no 2D points"
                                  : "2D points 0 to " + std::to_string(ids.size() - 1) + " only"));
    }
    const Point3DId listed = ids[element.point2d_idx];
    if (listed != id) {
      throw BadInput(what + "lists " + point2d + ", but " + source.Image(element.image_id) +
                     " gives that 2D point " +
                     (listed.Valid() ? "point " + IdText(listed) : "no 3D point (-1)"));
    }
    std::vector<bool>::reference seen = claimed.at(element.image_id)[element.point2d_idx];
    if (seen) throw BadInput(what + "lists " + point2d + " twice");
    seen = true;
  }
}

// A 2D point naming a 3D point whose track does not list it.
void CheckUnclaimed(const Reconstruction& model, const ModelImage& image,
                    const std::vector<bool>& claimed, const ColmapModelSource& source) {
  for (std::size_t i = 0; i < image.point3d_ids.size(); ++i) {
    const Point3DId id = image.point3d_ids[i];
    if (!id.Valid() || claimed[i]) continue;
    const bool exists = model.points.count(id) > 0;
    throw BadInput(source.Image(image.image_id) + ": 2D point " + std::to_string(i) + " of image " +
                   IdText(image.image_id) + " refers to point " + IdText(id) + ", " +
                   (exists ? "whose track in " + source.Point(id) + " does not list it"
                           : "which is not in " + FileName(source.points_path)));
  }
}

std::vector<std::string> MissingFiles(const std::string& dir, const std::string& extension) {
  std::vector<std::string> missing;
  for (const char* stem : {"cameras", "images", "points3D"}) {
    std::error_code error;
    if (!fs::is_regular_file(dir + "/" + stem + extension, error)) {
      missing.push_back(stem + extension);
    }
  }
  return missing;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return out;
}

// The BadInput for a folder without a complete model, naming what is missing.
[[noreturn]] void ThrowMissingModel(const std::string& dir, const std::vector<std::string>& text,
                                    const std::vector<std::string>& binary) {
  if (text.size() == 3 && binary.size() == 3) {
    throw BadInput(dir +
                   ": no COLMAP sparse model here: expected cameras.txt, images.txt and "
                   "points3D.txt (or cameras.bin, images.bin and points3D.bin)");
  }
  const bool is_text = text.size() <= binary.size();
  const std::vector<std::string>& missing = is_text ? text : binary;
  throw BadInput(dir + ": the COLMAP " + (is_text ? "text" : "binary") + " model is incomplete: " +
                 Join(missing) + (missing.size() == 1 ? " is" : " are") + " missing");
}

}  // namespace

int ColmapCameraModelId(const std::string& name) {
  for (int id = 0; id < static_cast<int>(std::size(kColmapModels)); ++id) {
    if (name == kColmapModels[id].name) return id;
  }
  return -1;
}

std::string ColmapCameraModelName(int model_id) {
  const bool known = model_id >= 0 && model_id < static_cast<int>(std::size(kColmapModels));
  return known ? kColmapModels[model_id].name : "";
}

int ColmapCameraModelParamCount(int model_id) {
  const bool known = model_id >= 0 && model_id < static_cast<int>(std::size(kColmapModels));
  return known ? kColmapModels[model_id].param_count : 0;
}

Camera CameraFromColmap(CameraId camera_id, int model_id, int width, int height,
                        const std::vector<double>& params, const std::string& where) {
  const std::string camera = where + ": camera " + IdText(camera_id);
  const std::string name = ColmapCameraModelName(model_id);
  if (name.empty()) {
    throw BadInput(camera + " has model id " + std::to_string(model_id) +
                   ", which is not a COLMAP camera model; " + kSupportedModels);
  }
  const int expected = ColmapCameraModelParamCount(model_id);
  if (static_cast<int>(params.size()) != expected) {
    throw BadInput(camera + " (" + name + ") has " + std::to_string(params.size()) +
                   " parameters, expected " + std::to_string(expected));
  }
  Camera result;
  result.camera_id = camera_id;
  result.width = width;
  result.height = height;
  result.model = CameraModel::kOpenCv;
  const auto& p = params;
  switch (model_id) {
    case static_cast<int>(CameraModel::kPinhole):
    case static_cast<int>(CameraModel::kOpenCv):
    case static_cast<int>(CameraModel::kFullOpenCv):
      result.model = static_cast<CameraModel>(model_id);
      result.params = params;
      return result;
    case kSimplePinholeId:
      result.params = {p[0], p[0], p[1], p[2], 0, 0, 0, 0};
      return result;
    case kSimpleRadialId:
      result.params = {p[0], p[0], p[1], p[2], p[3], 0, 0, 0};
      return result;
    case kRadialId:
      result.params = {p[0], p[0], p[1], p[2], p[3], p[4], 0, 0};
      return result;
    default:
      throw BadInput(camera + " has model " + name + ", which benthic does not support; " +
                     kSupportedModels);
  }
}

Rigid3d PoseFromColmap(const std::array<double, 7>& qt, const std::string& where) {
  Eigen::Quaterniond q(qt[0], qt[1], qt[2], qt[3]);
  const double norm = q.norm();
  if (norm == 0) throw BadInput(where + ": the quaternion QW QX QY QZ is zero");
  if (std::abs(norm - 1) > 1e-14) q.coeffs() /= norm;
  return {q, Eigen::Vector3d(qt[4], qt[5], qt[6])};
}

std::string ColmapModelSource::Image(ImageId id) const {
  const auto line = image_lines.find(id);
  return line == image_lines.end() ? images_path
                                   : images_path + " line " + std::to_string(line->second);
}

std::string ColmapModelSource::Point(Point3DId id) const {
  const auto line = point_lines.find(id);
  return line == point_lines.end() ? points_path
                                   : points_path + " line " + std::to_string(line->second);
}

void CheckColmapModelLinks(const Reconstruction& model, const ColmapModelSource& source) {
  Claimed claimed;
  for (const auto& [id, image] : model.images) {
    Ensure(image.points2d.size() == image.point3d_ids.size(),
           "image " + IdText(id) + ": points2d and point3d_ids differ in size");
    if (model.cameras.count(image.camera_id) == 0) {
      throw BadInput(source.Image(id) + ": image " + IdText(id) + " (" + image.name +
                     ") uses camera " + IdText(image.camera_id) + ", which is not in " +
                     FileName(source.cameras_path));
    }
    claimed[id].assign(image.point3d_ids.size(), false);
  }
  for (const auto& [id, point] : model.points) CheckTrack(model, id, point, source, claimed);
  for (const auto& [id, image] : model.images) {
    CheckUnclaimed(model, image, claimed.at(id), source);
  }
}

Reconstruction ReadColmapModel(const std::string& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    throw BadInput(dir + (fs::exists(dir, error) ? ": is not a folder" : ": no such folder") +
                   "; expected a COLMAP sparse model folder");
  }
  const std::vector<std::string> text = MissingFiles(dir, ".txt");
  const std::vector<std::string> binary = MissingFiles(dir, ".bin");
  Reconstruction model;
  if (text.empty()) {
    if (binary.empty()) {
      spdlog::warn(
          "{} holds both a text and a binary COLMAP model: reading the text files "
          "(COLMAP would read the binary ones)",
          dir);
    }
    model = ReadColmapTextModel(dir);
  } else if (binary.empty()) {
    model = ReadColmapBinaryModel(dir);
  } else {
    ThrowMissingModel(dir, text, binary);
  }
  const std::string rig_path = dir + "/rig.txt";
  if (fs::exists(rig_path, error)) ReadRigFile(rig_path, model);
  return model;
}

}  // namespace benthic
