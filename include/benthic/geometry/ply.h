#pragma once
// PLY files with any elements and properties: the one PLY codec of benthic. Point clouds and
// meshes (point_cloud.h, triangle_mesh.h) are read and written through it.
//
// A PLY file is a text header followed by a body:
//
//   ply
//   format binary_little_endian 1.0        (or ascii 1.0, or binary_big_endian 1.0)
//   comment any text
//   element vertex 3                       one element: a name and a row count
//   property float x                       a scalar property: type and name
//   property list uchar int vertex_indices a list property: count type, item type, name
//   end_header
//
// then every element's rows in header order, each row its properties in order: binary values
// of the declared types and byte order, or ascii numbers separated by white space. Types:
// char/int8, uchar/uint8, short/int16, ushort/uint16, int/int32, uint/uint32, float/float32,
// double/float64.
//
// In memory every property is a column of doubles (exact for every PLY type); a list property
// also has the item count of each row. Reading keeps every element and property, so a caller
// takes what it knows and ignores the rest.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace benthic {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;      // a list's item type
  std::optional<PlyType> list_count;     // set for a list property: the type of its counts
  std::vector<double> values;            // scalar: one per row; list: the items, row after row
  std::vector<std::uint32_t> list_sizes;  // list: the item count of each row

  bool IsList() const { return list_count.has_value(); }
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;  // rows
  std::vector<PlyProperty> properties;

  const PlyProperty* Find(std::string_view property) const;  // nullptr when absent
  // Appends a scalar column (its size must be `count`) or a list column.
  PlyProperty& AddScalar(std::string name, PlyType type, std::vector<double> values);
  PlyProperty& AddList(std::string name, PlyType count_type, PlyType item_type,
                       std::vector<std::uint32_t> sizes, std::vector<double> items);
};

struct PlyData {
  PlyFormat format = PlyFormat::kBinaryLittleEndian;
  std::vector<std::string> comments;  // without the "comment " prefix
  std::vector<PlyElement> elements;

  const PlyElement* Find(std::string_view element) const;  // nullptr when absent
};

// Reads a whole PLY file. BadInput naming the file for: a missing file, no "ply" magic, an
// unknown format or type, a malformed header line, a body shorter than the header promises, an
// ascii value that is not a number.
PlyData ReadPly(const std::string& path);

// Reads only the header: the elements with their counts and properties, no values (each
// property's columns are empty). Cheap on any size of file. BadInput as ReadPly's header.
PlyData ReadPlyHeader(const std::string& path);

// Writes `data` atomically in data.format. Each value is converted to its property's type
// (rounded to the nearest integer for integer types). InternalError when a column's size does
// not match its element's count. BadInput naming the file when it cannot be written.
void WritePly(const std::string& path, const PlyData& data);

// True when the file starts with the "ply" magic (it may still be malformed).
bool LooksLikePly(const std::string& path);

}  // namespace benthic
