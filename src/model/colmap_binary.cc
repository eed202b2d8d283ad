// COLMAP's binary model (cameras.bin, images.bin, points3D.bin); layout in colmap_model.h.
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/model/colmap_model.h"
#include "benthic/model/rig_file.h"
#include "colmap_common.h"

namespace benthic {
namespace {


constexpr std::uint64_t kNoPoint3D = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kMaxInt64 = std::numeric_limits<std::int64_t>::max();

// A binary file read whole. Values are assembled byte by byte, so that the little-endian
// files read the same on any host; every read checks that the bytes are there.
class BinaryReader {
 public:
  explicit BinaryReader(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw BadInput(path_ + ": cannot be read");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    bytes_ = bytes.str();
  }

  const std::string& Path() const { return path_; }
  [[noreturn]] void Fail(const std::string& what) const {
    throw BadInput(path_ + ": " + what + " (at byte " + std::to_string(pos_) + ")");
  }

  std::uint8_t U8(const std::string& what) { return static_cast<std::uint8_t>(Unsigned(1, what)); }
  std::uint32_t U32(const std::string& what) {
    return static_cast<std::uint32_t>(Unsigned(4, what));
  }
  std::uint64_t U64(const std::string& what) { return Unsigned(8, what); }
  double Real(const std::string& what) {
    const double value = std::bit_cast<double>(Unsigned(8, what));
    if (!std::isfinite(value)) Fail(what + " is not finite");
    return value;
  }
  std::string Name(const std::string& what) {
    const std::size_t end = bytes_.find('\0', pos_);
    if (end == std::string::npos) Fail("the file ends inside " + what);
    std::string name = bytes_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return name;
  }
  // A count of records of at least `min_bytes` each: checked against the bytes left, so that a
  // corrupt count is reported rather than allocated.
  std::size_t Count(std::size_t min_bytes, const std::string& what) {
    const std::uint64_t count = U64(what);
    if (count > (bytes_.size() - pos_) / min_bytes) {
      Fail(what + " is " + std::to_string(count) + ", more than the rest of the file can hold");
    }
    return static_cast<std::size_t>(count);
  }
  void ExpectEnd() const {
    if (pos_ != bytes_.size()) {
      Fail(std::to_string(bytes_.size() - pos_) + " bytes follow the last record");
    }
  }

 private:
  std::uint64_t Unsigned(int size, const std::string& what) {
    if (bytes_.size() - pos_ < static_cast<std::size_t>(size)) {
      Fail("the file ends inside " + what);
    }
    std::uint64_t value = 0;
    for (int i = 0; i < size; ++i) {
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    }
    pos_ += size;
    return value;
  }

  std::string path_;
  std::string bytes_;
  std::size_t pos_ = 0;
};

class BinaryWriter {
 public:
  void U8(std::uint8_t value) { Unsigned(value, 1); }
  void U32(std::int64_t value) {
    Ensure(value >= 0 && value < std::numeric_limits<std::uint32_t>::max(),
           "a COLMAP id or index out of uint32's range: " + std::to_string(value));
    Unsigned(static_cast<std::uint64_t>(value), 4);
  }
  void U64(std::uint64_t value) { Unsigned(value, 8); }
  void Real(double value) { Unsigned(std::bit_cast<std::uint64_t>(value), 8); }
  void Name(const std::string& name) { (bytes_ += name) += '\0'; }
  const std::string& Bytes() const { return bytes_; }

 private:
  void Unsigned(std::uint64_t value, int size) {
    for (int i = 0; i < size; ++i) bytes_ += static_cast<char>((value >> (8 * i)) & 0xff);
  }
  std::string bytes_;
};

int ImageSize(BinaryReader& file, const std::string& what) {
  const std::uint64_t size = file.U64(what);
  if (size == 0 || size > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    file.Fail(what + " is " + std::to_string(size));
  }
  return static_cast<int>(size);
}

void ReadCamerasBinary(const std::string& path, Reconstruction& model) {
  BinaryReader file(path);
  const std::size_t count = file.Count(24, "the number of cameras");
  for (std::size_t i = 0; i < count; ++i) {
    const CameraId id(file.U32("a camera id"));
    const std::string camera = "camera " + IdText(id);
    const int model_id = static_cast<std::int32_t>(file.U32("the model id of " + camera));
    const int width = ImageSize(file, "the width of " + camera);
    const int height = ImageSize(file, "the height of " + camera);
    std::vector<double> params(ColmapCameraModelParamCount(model_id));
    for (double& param : params) param = file.Real("a parameter of " + camera);
    if (model.cameras.count(id) > 0) file.Fail(camera + " appears twice");
    model.cameras.emplace(id, CameraFromColmap(id, model_id, width, height, params, path));
  }
  file.ExpectEnd();
}

void ReadPoints2D(BinaryReader& file, ModelImage& image, const std::string& what) {
  const std::size_t count = file.Count(24, "the number of 2D points of " + what);
  image.points2d.reserve(count);
  image.point3d_ids.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double x = file.Real("a 2D point of " + what);
    const double y = file.Real("a 2D point of " + what);
    image.points2d.emplace_back(x, y);
    const std::uint64_t id = file.U64("a POINT3D_ID of " + what);
    if (id != kNoPoint3D && id > kMaxInt64)
      file.Fail(what + " has POINT3D_ID " + std::to_string(id));
    image.point3d_ids.push_back(id == kNoPoint3D ? Point3DId() : Point3DId(std::int64_t(id)));
  }
}

void ReadImagesBinary(const std::string& path, Reconstruction& model) {
  BinaryReader file(path);
  const std::size_t count = file.Count(4 + 7 * 8 + 4 + 1 + 8, "the number of images");
  for (std::size_t i = 0; i < count; ++i) {
    ModelImage image;
    image.image_id = ImageId(file.U32("an image id"));
    const std::string what = "image " + IdText(image.image_id);
    std::array<double, 7> qt{};
    for (double& value : qt) value = file.Real("the pose of " + what);
    image.cam_from_world = PoseFromColmap(qt, path + ": " + what);
    image.camera_id = CameraId(file.U32("the camera id of " + what));
    image.name = file.Name("the name of " + what);
    ReadPoints2D(file, image, what);
    if (model.images.count(image.image_id) > 0) file.Fail(what + " appears twice");
    model.images.emplace(image.image_id, std::move(image));
  }
  file.ExpectEnd();
}

void ReadPointsBinary(const std::string& path, Reconstruction& model) {
  BinaryReader file(path);
  const std::size_t count = file.Count(8 + 3 * 8 + 3 + 8 + 8, "the number of points");
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t raw_id = file.U64("a point id");
    if (raw_id > kMaxInt64) file.Fail("point id " + std::to_string(raw_id) + " is out of range");
    const Point3DId id(static_cast<std::int64_t>(raw_id));
    const std::string what = "point " + IdText(id);
    Point3D point;
    for (int k = 0; k < 3; ++k) point.xyz[k] = file.Real("the position of " + what);
    for (std::uint8_t& c : point.rgb) c = file.U8("the colour of " + what);
    point.error = file.Real("the error of " + what);
    const std::size_t length = file.Count(8, "the track length of " + what);
    point.track.resize(length);
    for (TrackElement& element : point.track) {
      element.image_id = ImageId(file.U32("the track of " + what));
      element.point2d_idx = file.U32("the track of " + what);
    }
    if (model.points.count(id) > 0) file.Fail(what + " appears twice");
    model.points.emplace(id, std::move(point));
  }
  file.ExpectEnd();
}

std::string CamerasBinary(const Reconstruction& model) {
  BinaryWriter out;
  out.U64(model.cameras.size());
  for (const auto& [id, camera] : model.cameras) {
    out.U32(id.value);
    out.U32(static_cast<int>(camera.model));
    out.U64(static_cast<std::uint64_t>(camera.width));
    out.U64(static_cast<std::uint64_t>(camera.height));
    for (const double param : camera.params) out.Real(param);
  }
  return out.Bytes();
}

std::string ImagesBinary(const Reconstruction& model) {
  BinaryWriter out;
  out.U64(model.images.size());
  for (const auto& [id, image] : model.images) {
    Ensure(image.points2d.size() == image.point3d_ids.size(),
           "image " + IdText(id) + ": points2d and point3d_ids differ in size");
    out.U32(id.value);
    const Eigen::Quaterniond& q = image.cam_from_world.rotation;
    const Eigen::Vector3d& t = image.cam_from_world.translation;
    for (const double value : {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()}) out.Real(value);
    out.U32(image.camera_id.value);
    out.Name(image.name);
    out.U64(image.points2d.size());
    for (std::size_t i = 0; i < image.points2d.size(); ++i) {
      out.Real(image.points2d[i].x());
      out.Real(image.points2d[i].y());
      const Point3DId point = image.point3d_ids[i];
      out.U64(point.Valid() ? static_cast<std::uint64_t>(point.value) : kNoPoint3D);
    }
  }
  return out.Bytes();
}

std::string PointsBinary(const Reconstruction& model) {
  BinaryWriter out;
  out.U64(model.points.size());
  for (const auto& [id, point] : model.points) {
    out.U64(static_cast<std::uint64_t>(id.value));
    for (int k = 0; k < 3; ++k) out.Real(point.xyz[k]);
    for (const std::uint8_t c : point.rgb) out.U8(c);
    out.Real(point.error);
    out.U64(point.track.size());
    for (const TrackElement& element : point.track) {
      out.U32(element.image_id.value);
      out.U32(element.point2d_idx);
    }
  }
  return out.Bytes();
}

}  // namespace

void WriteColmapBinaryModel(const std::string& dir, const Reconstruction& model) {
  CheckDirectoryCanBeWritten(dir);
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir + "/cameras.bin", CamerasBinary(model));
  WriteFileAtomic(dir + "/images.bin", ImagesBinary(model));
  WriteFileAtomic(dir + "/points3D.bin", PointsBinary(model));
  WriteOrRemoveRigFile(dir, model);
}

Reconstruction ReadColmapBinaryModel(const std::string& dir) {
  ColmapModelSource source{
      dir + "/cameras.bin", dir + "/images.bin", dir + "/points3D.bin", {}, {}};
  Reconstruction model;
  ReadCamerasBinary(source.cameras_path, model);
  ReadImagesBinary(source.images_path, model);
  ReadPointsBinary(source.points_path, model);
  CheckColmapModelLinks(model, source);
  return model;
}

}  // namespace benthic
