// Point clouds: the PLY file and COLMAP's visibility file (point_cloud.h).
#include "benthic/geometry/point_cloud.h"

#include <algorithm>

#include <bit>
#include <cstring>
#include <fstream>
#include <limits>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"
#include "vertex_columns.h"

namespace benthic {
namespace {

using namespace ply_detail;

template <typename T>
void Append(std::string& out, T value) {
  static_assert(std::endian::native == std::endian::little, "the visibility file is little-endian");
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
bool Take(const std::string& data, std::size_t& pos, T& value) {
  if (pos + sizeof(T) > data.size()) return false;
  std::memcpy(&value, data.data() + pos, sizeof(T));
  pos += sizeof(T);
  return true;
}

template <typename T>
void CheckSize(const std::vector<T>& column, std::size_t n, const char* what) {
  Ensure(column.empty() || column.size() == n,
         std::string("point cloud: ") + what + " has " + std::to_string(column.size()) +
             " entries for " + std::to_string(n) + " points");
}

}  // namespace

void PointCloud::AddViews(std::span<const std::uint32_t> views) {
  if (view_offsets.empty()) view_offsets.push_back(0);
  view_indices.insert(view_indices.end(), views.begin(), views.end());
  Ensure(view_indices.size() <= std::numeric_limits<std::uint32_t>::max(),
         "point cloud: more views than 32-bit offsets can hold");
  view_offsets.push_back(static_cast<std::uint32_t>(view_indices.size()));
}

void CheckPointCloud(const PointCloud& cloud) {
  const std::size_t n = cloud.size();
  CheckSize(cloud.normals, n, "normals");
  CheckSize(cloud.colours, n, "colours");
  CheckSize(cloud.scales, n, "scales");
  CheckSize(cloud.confidences, n, "confidences");
  if (!cloud.HasViews()) return;
  Ensure(cloud.view_offsets.size() == n + 1 && cloud.view_offsets.front() == 0 &&
             cloud.view_offsets.back() == cloud.view_indices.size(),
         "point cloud: the views do not match the points");
}

PointCloud ReadPointCloud(const std::string& path) {
  const PlyData ply = ReadPly(path);
  const PlyElement* vertex = ply.Find("vertex");
  if (vertex == nullptr) throw BadInput(path + ": the PLY file has no vertex element");
  PointCloud cloud;
  cloud.positions = Positions(*vertex, path);
  CheckFinite(cloud.positions, path);
  const std::vector<Eigen::Vector3d> normals = Vector3Columns(*vertex, "nx", "ny", "nz", path);
  cloud.normals.reserve(normals.size());
  for (const Eigen::Vector3d& n : normals) cloud.normals.push_back(n.cast<float>());
  cloud.colours = ColourColumns(*vertex, path);
  cloud.scales = FloatColumn(*vertex, vertex->Find("scale") ? "scale" : "value", path);
  cloud.confidences = FloatColumn(*vertex, "confidence", path);
  return cloud;
}

void WritePointCloud(const std::string& path, const PointCloud& cloud,
                     const std::vector<std::string>& comments) {
  CheckPointCloud(cloud);
  PlyData ply;
  ply.comments = comments;
  PlyElement& vertex = ply.elements.emplace_back();
  vertex.name = "vertex";
  vertex.count = cloud.size();
  AddVector3(vertex, "x", "y", "z", PlyType::kFloat32, cloud.positions);
  if (cloud.HasNormals()) AddVector3(vertex, "nx", "ny", "nz", PlyType::kFloat32, cloud.normals);
  if (cloud.HasColours()) AddColours(vertex, cloud.colours);
  if (cloud.HasScales()) AddFloatColumn(vertex, "scale", cloud.scales);
  if (cloud.HasConfidences()) AddFloatColumn(vertex, "confidence", cloud.confidences);
  if (cloud.HasViews()) {  // the count only: the visibility file holds which images
    std::vector<double> views(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) views[i] = static_cast<double>(std::min<std::size_t>(cloud.Views(i).size(), 255));
    vertex.AddScalar("views", PlyType::kUint8, std::move(views));
  }
  WritePly(path, ply);
}

void ReadVisibility(const std::string& path, PointCloud& cloud) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  std::uint64_t count = 0;
  if (!Take(data, pos, count)) throw BadInput(path + ": too short for a visibility file");
  if (count != cloud.size()) {
    throw BadInput(path + ": lists the images of " + std::to_string(count) +
                   " points, but the cloud has " + std::to_string(cloud.size()));
  }
  cloud.view_offsets.assign(1, 0);
  cloud.view_indices.clear();
  for (std::uint64_t i = 0; i < count; ++i) {
    std::uint32_t n = 0;
    if (!Take(data, pos, n) || pos + std::size_t{4} * n > data.size()) {
      throw BadInput(path + ": ends early, in point " + std::to_string(i) + " (truncated?)");
    }
    const std::size_t first = cloud.view_indices.size();
    if (first + n > std::numeric_limits<std::uint32_t>::max()) {
      throw BadInput(path + ": lists more image indices than benthic can hold (2^32)");
    }
    cloud.view_indices.resize(first + n);
    // A point seen by no image copies nothing (and the vector may have no storage yet).
    if (n > 0) {
      std::memcpy(cloud.view_indices.data() + first, data.data() + pos, std::size_t{4} * n);
    }
    pos += std::size_t{4} * n;
    cloud.view_offsets.push_back(static_cast<std::uint32_t>(cloud.view_indices.size()));
  }
  if (pos != data.size()) {
    throw BadInput(path + ": has " + std::to_string(data.size() - pos) +
                   " bytes after the last point (not a visibility file of this cloud?)");
  }
}

void WriteVisibility(const std::string& path, const PointCloud& cloud) {
  CheckPointCloud(cloud);
  Ensure(cloud.HasViews() || cloud.size() == 0, "point cloud: no views to write to " + path);
  std::string out;
  out.reserve(8 + 4 * (cloud.size() + cloud.view_indices.size()));
  Append<std::uint64_t>(out, cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto views = cloud.Views(i);
    Append<std::uint32_t>(out, static_cast<std::uint32_t>(views.size()));
    for (const std::uint32_t v : views) Append(out, v);
  }
  WriteFileAtomic(path, out);
}

}  // namespace benthic
