// COLMAP's text model (cameras.txt, images.txt, points3D.txt); layout in colmap_model.h.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/model/colmap_model.h"
#include "benthic/model/rig_file.h"
#include "colmap_common.h"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using colmap_detail::kSupportedModels;

// COLMAP's ids are uint32 and uint32's maximum means "invalid" there.
constexpr std::int64_t kMaxColmapId = std::numeric_limits<std::uint32_t>::max() - 1;
constexpr std::int64_t kMaxInt64 = std::numeric_limits<std::int64_t>::max();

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
    Ensure(id == camera.camera_id && id.value <= kMaxColmapId, "camera id " + IdText(id));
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
    throw BadInput("image " + IdText(image.image_id) + " is named '" + image.name +
                   "': COLMAP's images.txt cannot hold an empty name or one with white space; "
                   "rename the image file");
  }
}

// The quaternion is written as stored: it is unit already, and normalising it again (as COLMAP
// does) could change its last digit and so break the exact round trip.
void AppendImage(std::string& out, const ModelImage& image) {
  Ensure(image.points2d.size() == image.point3d_ids.size(),
         "image " + IdText(image.image_id) + ": points2d and point3d_ids differ in size");
  Ensure(image.image_id.value <= kMaxColmapId, "image id " + IdText(image.image_id));
  CheckImageName(image);
  const Eigen::Quaterniond& q = image.cam_from_world.rotation;
  const Eigen::Vector3d& t = image.cam_from_world.translation;
  AppendInt(out, image.image_id.value);
  for (const double value : {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()}) {
    AppendReal(out += ' ', value);
  }
  out += ' ' + IdText(image.camera_id) + ' ' + image.name + '\n';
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
      out += IdText(point.track[i].image_id) + ' ' + std::to_string(point.track[i].point2d_idx);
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
      file.Fail("camera " + IdText(id) + " has model '" + name +
                "', which is not a COLMAP camera model; " + kSupportedModels);
    }
    const int max_size = std::numeric_limits<int>::max();
    const int width = static_cast<int>(file.Integer(2, "WIDTH", 1, max_size));
    const int height = static_cast<int>(file.Integer(3, "HEIGHT", 1, max_size));
    std::vector<double> params;
    for (std::size_t i = 4; i < file.NumFields(); ++i) params.push_back(file.Real(i, "PARAMS"));
    const auto [first, added] = lines.emplace(id, file.Line());
    if (!added) {
      file.Fail("camera " + IdText(id) + " appears twice (also line " + std::to_string(first->second) +
                ")");
    }
    model.cameras.emplace(id, CameraFromColmap(id, model_id, width, height, params, file.Where()));
  }
}

void ReadPoints2D(const TextFile& file, ModelImage& image) {
  if (file.NumFields() % 3 != 0) {
    file.Fail("expected X Y POINT3D_ID for every 2D point of image " + IdText(image.image_id) +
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

}  // namespace

std::vector<ColmapTextImage> ReadColmapImagesText(const std::string& path,
                                                  ColmapPoints2D points2d) {
  TextFile file(path);
  std::vector<ColmapTextImage> images;
  std::map<ImageId, std::size_t> lines;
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
    const auto [first, added] = lines.emplace(image.image_id, file.Line());
    if (!added) {
      file.Fail("image " + IdText(image.image_id) + " appears twice (also line " +
                std::to_string(first->second) + ")");
    }
    if (!file.NextLine()) {
      file.Fail("the file ends before the line of 2D points of image " + IdText(image.image_id));
    }
    if (points2d == ColmapPoints2D::kRead) ReadPoints2D(file, image);
    images.push_back({std::move(image), first->second});
  }
  return images;
}

std::vector<ColmapTextPoint> ReadColmapPointsText(const std::string& path) {
  TextFile file(path);
  std::vector<ColmapTextPoint> points;
  std::map<Point3DId, std::size_t> lines;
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
    const auto [first, added] = lines.emplace(id, file.Line());
    if (!added) {
      file.Fail("point " + IdText(id) + " appears twice (also line " + std::to_string(first->second) +
                ")");
    }
    points.push_back({id, std::move(point), first->second});
  }
  return points;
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
  for (ColmapTextImage& record : ReadColmapImagesText(source.images_path)) {
    source.image_lines.emplace(record.image.image_id, record.line);
    model.images.emplace(record.image.image_id, std::move(record.image));
  }
  for (ColmapTextPoint& record : ReadColmapPointsText(source.points_path)) {
    source.point_lines.emplace(record.id, record.line);
    model.points.emplace(record.id, std::move(record.point));
  }
  CheckColmapModelLinks(model, source);
  return model;
}

}  // namespace benthic
