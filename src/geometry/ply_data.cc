// The PLY type table and the in-memory elements and properties (ply.h).
#include <utility>

#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"
#include "ply_types.h"

namespace benthic {
namespace ply_detail {
namespace {

struct TypeEntry {
  const char* name;  // the name benthic writes
  const char* alias;  // the sized name, also read
  PlyType type;
  int size;
};
constexpr TypeEntry kTypes[] = {
    {"char", "int8", PlyType::kInt8, 1},        {"uchar", "uint8", PlyType::kUint8, 1},
    {"short", "int16", PlyType::kInt16, 2},     {"ushort", "uint16", PlyType::kUint16, 2},
    {"int", "int32", PlyType::kInt32, 4},       {"uint", "uint32", PlyType::kUint32, 4},
    {"float", "float32", PlyType::kFloat32, 4}, {"double", "float64", PlyType::kFloat64, 8}};

const TypeEntry& EntryOf(PlyType type) {
  for (const TypeEntry& e : kTypes) {
    if (e.type == type) return e;
  }
  throw InternalError("unknown PlyType");
}

}  // namespace

int SizeOf(PlyType type) { return EntryOf(type).size; }
const char* TypeName(PlyType type) { return EntryOf(type).name; }

bool ParseType(const std::string& word, PlyType& type) {
  for (const TypeEntry& e : kTypes) {
    if (word == e.name || word == e.alias) {
      type = e.type;
      return true;
    }
  }
  return false;
}

}  // namespace ply_detail

const PlyProperty* PlyElement::Find(std::string_view property) const {
  for (const PlyProperty& p : properties) {
    if (p.name == property) return &p;
  }
  return nullptr;
}

PlyProperty& PlyElement::AddScalar(std::string name, PlyType type, std::vector<double> values) {
  Ensure(values.size() == count, "PLY element " + this->name + ": property " + name + " has " +
                                     std::to_string(values.size()) + " values for " +
                                     std::to_string(count) + " rows");
  PlyProperty& p = properties.emplace_back();
  p.name = std::move(name);
  p.type = type;
  p.values = std::move(values);
  return p;
}

PlyProperty& PlyElement::AddList(std::string name, PlyType count_type, PlyType item_type,
                                 std::vector<std::uint32_t> sizes, std::vector<double> items) {
  Ensure(sizes.size() == count, "PLY element " + this->name + ": list " + name + " has " +
                                    std::to_string(sizes.size()) + " rows for " +
                                    std::to_string(count));
  PlyProperty& p = properties.emplace_back();
  p.name = std::move(name);
  p.type = item_type;
  p.list_count = count_type;
  p.list_sizes = std::move(sizes);
  p.values = std::move(items);
  return p;
}

const PlyElement* PlyData::Find(std::string_view element) const {
  for (const PlyElement& e : elements) {
    if (e.name == element) return &e;
  }
  return nullptr;
}

}  // namespace benthic
