// COLMAP's text model (cameras.txt, images.txt, points3D.txt), COLMAP's camera models, the
// checks shared with the binary reader (colmap_binary.cc) and the choice between the two.
#include "benthic/sfm/colmap_model.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/sfm/rig_file.h"

namespace benthic {
namespace {

namespace fs = std::filesystem;

// COLMAP's ids are uint32 and uint32's maximum means "invalid" there.
constexpr std::int64_t kMaxColmapId = std::numeric_limits<std::uint32_t>::max() - 1;
constexpr std::int64_t kMaxInt64 = std::numeric_limits<std::int64_t>::max();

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
constexpr const char* kSupportedModels =
    "benthic reads PINHOLE, OPENCV and FULL_OPENCV, and SIMPLE_PINHOLE, SIMPLE_RADIAL and RADIAL "
    "as OPENCV";

template <typename Tag>
std::string Str(Id<Tag> id) {
  return std::to_string(id.value);
}
std::string FileName(const std::string& path) { return fs::path(path).filename().string(); }

// ---- Writing ----

// A number as COLMAP writes it: an ostream with precision 17, i.e. printf's %.17g.
void AppendReal(std::string& out, double value) {
  char buffer[32];
  const auto end =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17).ptr;
  out.append(buffer, end);
}
void AppendInt(std::string& out, std::int64_t value) { out += std::to_string(value); }

std::size_t NumObservations(const Reconstruction& model) {
  std::size_t count = 0;
  for (const auto& [id, image] : model.images) {
    for (const Point3DId point : image.point3d_ids) count += point.Valid() ? 1 : 0;
  }
  return count;
}
double Mean(std::size_t total, std::size_t count) {
  return count == 0 ? 0.0 : static_cast<double>(total) / static_cast<double>(count);
}

std::string CamerasText(const Reconstruction& model) {
  std::string out =
      "# Camera list with one line of data per camera:\n"
      "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
      "# Number of cameras: " +
      std::to_string(model.cameras.size()) + "\n";
  for (const auto& [id, camera] : model.cameras) {
    Ensure(id == camera.camera_id && id.value <= kMaxColmapId, "camera id " + Str(id));
    AppendInt(out, id.value);
    out += ' ' + CameraModelName(camera.model) + ' ' + std::to_string(camera.width) + ' ' +
           std::to_string(camera.height);
    for (const double param : camera.params) AppendReal(out += ' ', param);
    out += '\n';
  }
  return out;
}

void CheckImageName(const ModelImage& image) {
  if (image.name.empty() || image.name.find_first_of(" \t\r\n") != std::string::npos) {
    throw BadInput("image " + Str(image.image_id) + " is named '" + image.name +
                   "': COLMAP's images.txt cannot hold an empty name or one with white space; "
                   "rename the image file");
  }
}

// The quaternion is written as stored: it is unit already, and normalising it again (as COLMAP
// does) could change its last digit and so break the exact round trip.
void AppendImage(std::string& out, const ModelImage& image) {
  Ensure(image.points2d.size() == image.point3d_ids.size(),
         "image " + Str(image.image_id) + ": points2d and point3d_ids differ in size");
  Ensure(image.image_id.value <= kMaxColmapId, "image id " + Str(image.image_id));
  CheckImageName(image);
  const Eigen::Quaterniond& q = image.cam_from_world.rotation;
  const Eigen::Vector3d& t = image.cam_from_world.translation;
  AppendInt(out, image.image_id.value);
  for (const double value : {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()}) {
    AppendReal(out += ' ', value);
  }
  out += ' ' + Str(image.camera_id) + ' ' + image.name + '\n';
  for (std::size_t i = 0; i < image.points2d.size(); ++i) {
    if (i > 0) out += ' ';
    AppendReal(out, image.points2d[i].x());
    AppendReal(out += ' ', image.points2d[i].y());
    AppendInt(out += ' ', image.point3d_ids[i].Valid() ? image.point3d_ids[i].value : -1);
  }
  out += '\n';
}

std::string ImagesText(const Reconstruction& model) {
  std::string out =
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      "# Number of images: " +
      std::to_string(model.images.size()) + ", mean observations per image: ";
  AppendReal(out, Mean(NumObservations(model), model.images.size()));
  out += '\n';
  for (const auto& [id, image] : model.images) AppendImage(out, image);
  return out;
}

// COLMAP ends the line with "ERROR " and then the track, so a point without a track keeps a
// trailing space: kept here so that the files match COLMAP's byte for byte.
std::string PointsText(const Reconstruction& model) {
  std::string out =
      "# 3D point list with one line of data per point:\n"
      "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
      "# Number of points: " +
      std::to_string(model.points.size()) + ", mean track length: ";
  AppendReal(out, Mean(NumObservations(model), model.points.size()));
  out += '\n';
  for (const auto& [id, point] : model.points) {
    AppendInt(out, id.value);
    for (int i = 0; i < 3; ++i) AppendReal(out += ' ', point.xyz[i]);
    for (const std::uint8_t c : point.rgb) AppendInt(out += ' ', c);
    AppendReal(out += ' ', point.error);
    out += ' ';
    for (std::size_t i = 0; i < point.track.size(); ++i) {
      if (i > 0) out += ' ';
      out += Str(point.track[i].image_id) + ' ' + std::to_string(point.track[i].point2d_idx);
    }
    out += '\n';
  }
  return out;
}

// ---- Reading ----

// A text file read whole and walked line by line; messages name the file and the line.
class TextFile {
 public:
  explicit TextFile(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw BadInput(path_ + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    text_ = text.str();
  }

  // The next line that is neither empty nor a comment; false at the end of the file.
  bool NextRecord() {
    while (NextLine()) {
      if (!fields_.empty() && fields_[0][0] != '#') return true;
    }
    return false;
  }
  // The next line whatever it holds (images.txt's line of 2D points may be empty).
  bool NextLine() {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    Split(std::string_view(text_).substr(pos_, end - pos_));
    pos_ = end + 1;
    ++line_;
    return true;
  }

  std::size_t NumFields() const { return fields_.size(); }
  std::string_view Field(std::size_t i) const { return fields_[i]; }
  std::size_t Line() const { return line_; }
  std::string Where() const { return path_ + " line " + std::to_string(line_); }
  [[noreturn]] void Fail(const std::string& what) const { throw BadInput(Where() + ": " + what); }

  double Real(std::size_t i, std::string_view name) const {
    std::string_view s = fields_[i];
    if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);
    double value = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error == std::errc::result_out_of_range ||
        (error == std::errc() && !std::isfinite(value))) {
      Fail(std::string(name) + " is not a finite number: '" + std::string(fields_[i]) + "'");
    }
    if (error != std::errc() || end != s.data() + s.size()) {
      Fail(std::string(name) + " is not a number: '" + std::string(fields_[i]) + "'");
    }
    return value;
  }
  std::int64_t Integer(std::size_t i, std::string_view name, std::int64_t min,
                       std::int64_t max) const {
    const std::string_view s = fields_[i];
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error != std::errc() || end != s.data() + s.size() || value < min || value > max) {
      Fail(std::string(name) + " must be an integer from " + std::to_string(min) + " to " +
           std::to_string(max) + ", not '" + std::string(s) + "'");
    }
    return value;
  }

 private:
  void Split(std::string_view line) {
    fields_.clear();
    std::size_t i = 0;
    while (true) {
      i = line.find_first_not_of(" \t\r", i);
      if (i == std::string_view::npos) return;
      const std::size_t end = std::min(line.find_first_of(" \t\r", i), line.size());
      fields_.push_back(line.substr(i, end - i));
      i = end;
    }
  }

  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::vector<std::string_view> fields_;
};

void ReadCamerasText(const std::string& path, Reconstruction& model) {
  TextFile file(path);
  std::map<CameraId, std::size_t> lines;
  while (file.NextRecord()) {
    if (file.NumFields() < 4) file.Fail("expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]");
    const CameraId id(file.Integer(0, "CAMERA_ID", 0, kMaxColmapId));
    const std::string name(file.Field(1));
    const int model_id = ColmapCameraModelId(name);
    if (model_id < 0) {
      file.Fail("camera " + Str(id) + " has model '" + name +
                "', which is not a COLMAP camera model; " + kSupportedModels);
    }
    const int max_size = std::numeric_limits<int>::max();
    const int width = static_cast<int>(file.Integer(2, "WIDTH", 1, max_size));
    const int height = static_cast<int>(file.Integer(3, "HEIGHT", 1, max_size));
    std::vector<double> params;
    for (std::size_t i = 4; i < file.NumFields(); ++i) params.push_back(file.Real(i, "PARAMS"));
    const auto [first, added] = lines.emplace(id, file.Line());
    if (!added) {
      file.Fail("camera " + Str(id) + " appears twice (also line " + std::to_string(first->second) +
                ")");
    }
    model.cameras.emplace(id, CameraFromColmap(id, model_id, width, height, params, file.Where()));
  }
}

void ReadPoints2D(const TextFile& file, ModelImage& image) {
  if (file.NumFields() % 3 != 0) {
    file.Fail("expected X Y POINT3D_ID for every 2D point of image " + Str(image.image_id) +
              ", got " + std::to_string(file.NumFields()) + " numbers");
  }
  const std::size_t count = file.NumFields() / 3;
  image.points2d.reserve(count);
  image.point3d_ids.reserve(count);
  for (std::size_t i = 0; i < 3 * count; i += 3) {
    image.points2d.emplace_back(file.Real(i, "X"), file.Real(i + 1, "Y"));
    image.point3d_ids.emplace_back(file.Integer(i + 2, "POINT3D_ID", -1, kMaxInt64));
  }
}

void ReadImagesText(const std::string& path, Reconstruction& model, ColmapModelSource& source) {
  TextFile file(path);
  while (file.NextRecord()) {
    if (file.NumFields() != 10) {
      file.Fail(std::string("expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME") +
                (file.NumFields() > 10 ? " (an image name cannot hold spaces)" : ""));
    }
    ModelImage image;
    image.image_id = ImageId(file.Integer(0, "IMAGE_ID", 0, kMaxColmapId));
    static const char* const kNames[] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
    std::array<double, 7> qt{};
    for (std::size_t i = 0; i < 7; ++i) qt[i] = file.Real(i + 1, kNames[i]);
    image.cam_from_world = PoseFromColmap(qt, file.Where());
    image.camera_id = CameraId(file.Integer(8, "CAMERA_ID", 0, kMaxColmapId));
    image.name = file.Field(9);
    const auto [first, added] = source.image_lines.emplace(image.image_id, file.Line());
    if (!added) {
      file.Fail("image " + Str(image.image_id) + " appears twice (also line " +
                std::to_string(first->second) + ")");
    }
    if (!file.NextLine()) {
      file.Fail("the file ends before the line of 2D points of image " + Str(image.image_id));
    }
    ReadPoints2D(file, image);
    model.images.emplace(image.image_id, std::move(image));
  }
}

void ReadPointsText(const std::string& path, Reconstruction& model, ColmapModelSource& source) {
  TextFile file(path);
  while (file.NextRecord()) {
    if (file.NumFields() < 8 || (file.NumFields() - 8) % 2 != 0) {
      file.Fail("expected POINT3D_ID X Y Z R G B ERROR TRACK[] as (IMAGE_ID POINT2D_IDX)");
    }
    const Point3DId id(file.Integer(0, "POINT3D_ID", 0, kMaxInt64));
    Point3D point;
    point.xyz = {file.Real(1, "X"), file.Real(2, "Y"), file.Real(3, "Z")};
    static const char* const kChannels[] = {"R", "G", "B"};
    for (std::size_t c = 0; c < 3; ++c) {
      point.rgb[c] = static_cast<std::uint8_t>(file.Integer(4 + c, kChannels[c], 0, 255));
    }
    point.error = file.Real(7, "ERROR");
    for (std::size_t i = 8; i < file.NumFields(); i += 2) {
      point.track.push_back(
          {ImageId(file.Integer(i, "IMAGE_ID", 0, kMaxColmapId)),
           static_cast<std::uint32_t>(file.Integer(i + 1, "POINT2D_IDX", 0, kMaxColmapId))});
    }
    const auto [first, added] = source.point_lines.emplace(id, file.Line());
    if (!added) {
      file.Fail("point " + Str(id) + " appears twice (also line " + std::to_string(first->second) +
                ")");
    }
    model.points.emplace(id, std::move(point));
  }
}

// ---- Links ----

using Claimed = std::map<ImageId, std::vector<bool>>;  // 2D points listed by a track

void CheckTrack(const Reconstruction& model, Point3DId id, const Point3D& point,
                const ColmapModelSource& source, Claimed& claimed) {
  const std::string what = source.Point(id) + ": point " + Str(id) + "'s track ";
  for (const TrackElement& element : point.track) {
    const std::string image = "image " + Str(element.image_id);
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
                     (listed.Valid() ? "point " + Str(listed) : "no 3D point (-1)"));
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
                   Str(image.image_id) + " refers to point " + Str(id) + ", " +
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
  const std::string camera = where + ": camera " + Str(camera_id);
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
           "image " + Str(id) + ": points2d and point3d_ids differ in size");
    if (model.cameras.count(image.camera_id) == 0) {
      throw BadInput(source.Image(id) + ": image " + Str(id) + " (" + image.name +
                     ") uses camera " + Str(image.camera_id) + ", which is not in " +
                     FileName(source.cameras_path));
    }
    claimed[id].assign(image.point3d_ids.size(), false);
  }
  for (const auto& [id, point] : model.points) CheckTrack(model, id, point, source, claimed);
  for (const auto& [id, image] : model.images) {
    CheckUnclaimed(model, image, claimed.at(id), source);
  }
}

void WriteColmapTextModel(const std::string& dir, const Reconstruction& model) {
  CheckDirectoryCanBeWritten(dir);
  fs::create_directories(dir);
  WriteFileAtomic(dir + "/cameras.txt", CamerasText(model));
  WriteFileAtomic(dir + "/images.txt", ImagesText(model));
  WriteFileAtomic(dir + "/points3D.txt", PointsText(model));
  WriteOrRemoveRigFile(dir, model);
}

Reconstruction ReadColmapTextModel(const std::string& dir) {
  ColmapModelSource source{
      dir + "/cameras.txt", dir + "/images.txt", dir + "/points3D.txt", {}, {}};
  Reconstruction model;
  ReadCamerasText(source.cameras_path, model);
  ReadImagesText(source.images_path, model, source);
  ReadPointsText(source.points_path, model, source);
  CheckColmapModelLinks(model, source);
  return model;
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
