#pragma once
// The PLY type names and sizes, shared by the reader and the writer (private to geometry).
#include <string>

#include "benthic/geometry/ply.h"

namespace benthic::ply_detail {

int SizeOf(PlyType type);
// "float" or "float32" -> kFloat32, ...; false for an unknown name.
bool ParseType(const std::string& word, PlyType& type);
// The name written in headers: "float", "uchar", ...
const char* TypeName(PlyType type);

}  // namespace benthic::ply_detail
