#pragma once
// Per-vertex columns of a PLY element as Eigen vectors, both ways (private to geometry): shared
// by the point cloud and the mesh files.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "benthic/geometry/ply.h"

namespace benthic::ply_detail {

// The scalar columns a, b, c as vectors; empty when any of them is missing. BadInput naming
// `path` when one is a list.
std::vector<Eigen::Vector3d> Vector3Columns(const PlyElement& e, const char* a, const char* b,
                                            const char* c, const std::string& path);
// red green blue as 0..1: 8-bit values / 255, float values as they are. Empty when missing.
std::vector<Eigen::Vector3f> ColourColumns(const PlyElement& e, const std::string& path);
// One scalar column as float; empty when missing.
std::vector<float> FloatColumn(const PlyElement& e, const char* name, const std::string& path);
// The positions x y z; BadInput naming `path` when they are missing.
std::vector<Eigen::Vector3d> Positions(const PlyElement& e, const std::string& path);
// BadInput naming `path` and the vertex when a coordinate is NaN or infinite.
void CheckFinite(const std::vector<Eigen::Vector3d>& positions, const std::string& path);

template <typename Vector>
void AddVector3(PlyElement& e, const char* a, const char* b, const char* c, PlyType type,
                const std::vector<Vector>& values) {
  const char* names[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> column(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) column[i] = static_cast<double>(values[i][k]);
    e.AddScalar(names[k], type, std::move(column));
  }
}
// As uchar red green blue: each channel clamped to 0..1, times 255, rounded.
void AddColours(PlyElement& e, const std::vector<Eigen::Vector3f>& colours);
void AddFloatColumn(PlyElement& e, const char* name, const std::vector<float>& values);

}  // namespace benthic::ply_detail
