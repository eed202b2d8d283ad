// Per-vertex PLY columns as Eigen vectors (vertex_columns.h).
#include "vertex_columns.h"

#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"

namespace benthic::ply_detail {
namespace {

const PlyProperty* Scalar(const PlyElement& e, const char* name, const std::string& path) {
  const PlyProperty* p = e.Find(name);
  if (p != nullptr && p->IsList()) {
    throw BadInput(path + ": the PLY property " + e.name + "." + name +
                   " is a list; a single value per row was expected");
  }
  return p;
}

}  // namespace

std::vector<Eigen::Vector3d> Vector3Columns(const PlyElement& e, const char* a, const char* b,
                                            const char* c, const std::string& path) {
  const PlyProperty* x = Scalar(e, a, path);
  const PlyProperty* y = Scalar(e, b, path);
  const PlyProperty* z = Scalar(e, c, path);
  if (x == nullptr || y == nullptr || z == nullptr) return {};
  std::vector<Eigen::Vector3d> out(e.count);
  for (std::size_t i = 0; i < e.count; ++i) out[i] = {x->values[i], y->values[i], z->values[i]};
  return out;
}

std::vector<Eigen::Vector3f> ColourColumns(const PlyElement& e, const std::string& path) {
  const std::vector<Eigen::Vector3d> rgb = Vector3Columns(e, "red", "green", "blue", path);
  if (rgb.empty()) return {};
  const PlyType type = e.Find("red")->type;
  const bool real = type == PlyType::kFloat32 || type == PlyType::kFloat64;
  const float unit = real ? 1.f : 1.f / 255.f;
  std::vector<Eigen::Vector3f> out(rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) out[i] = rgb[i].cast<float>() * unit;
  return out;
}

std::vector<float> FloatColumn(const PlyElement& e, const char* name, const std::string& path) {
  const PlyProperty* p = Scalar(e, name, path);
  if (p == nullptr) return {};
  return std::vector<float>(p->values.begin(), p->values.end());
}

std::vector<Eigen::Vector3d> Positions(const PlyElement& e, const std::string& path) {
  if (e.Find("x") == nullptr || e.Find("y") == nullptr || e.Find("z") == nullptr) {
    throw BadInput(path + ": the PLY vertices have no x, y, z properties");
  }
  return Vector3Columns(e, "x", "y", "z", path);
}

void CheckFinite(const std::vector<Eigen::Vector3d>& positions, const std::string& path) {
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!positions[i].allFinite()) {
      throw BadInput(path + ": vertex " + std::to_string(i) +
                     " has a non-finite coordinate (NaN or infinity); remove it first");
    }
  }
}

void AddColours(PlyElement& e, const std::vector<Eigen::Vector3f>& colours) {
  std::vector<Eigen::Vector3f> bytes(colours.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      bytes[i][k] = static_cast<float>(std::lround(std::clamp(colours[i][k], 0.f, 1.f) * 255));
    }
  }
  AddVector3(e, "red", "green", "blue", PlyType::kUint8, bytes);
}

void AddFloatColumn(PlyElement& e, const char* name, const std::vector<float>& values) {
  e.AddScalar(name, PlyType::kFloat32, std::vector<double>(values.begin(), values.end()));
}

}  // namespace benthic::ply_detail
