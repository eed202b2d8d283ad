// PLY reading (ascii, binary little- and big-endian) and binary PLY writing.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/eval/model.h"

namespace benthic {
namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct Property {
  std::string name;
  Type type = Type::kFloat32;
  bool is_list = false;
  Type count_type = Type::kUint8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

int SizeOf(Type t) {
  switch (t) {
    case Type::kInt8: case Type::kUint8: return 1;
    case Type::kInt16: case Type::kUint16: return 2;
    case Type::kInt32: case Type::kUint32: case Type::kFloat32: return 4;
    case Type::kFloat64: return 8;
  }
  return 0;
}

bool ParseType(const std::string& word, Type& type) {
  static const std::pair<const char*, Type> kNames[] = {
      {"char", Type::kInt8},     {"int8", Type::kInt8},       {"uchar", Type::kUint8},
      {"uint8", Type::kUint8},   {"short", Type::kInt16},     {"int16", Type::kInt16},
      {"ushort", Type::kUint16}, {"uint16", Type::kUint16},   {"int", Type::kInt32},
      {"int32", Type::kInt32},   {"uint", Type::kUint32},     {"uint32", Type::kUint32},
      {"float", Type::kFloat32}, {"float32", Type::kFloat32}, {"double", Type::kFloat64},
      {"float64", Type::kFloat64}};
  for (const auto& [name, t] : kNames) {
    if (word == name) {
      type = t;
      return true;
    }
  }
  return false;
}

// Reads values from the body of a PLY file held in memory.
class BodyReader {
 public:
  BodyReader(const std::string& data, std::size_t offset, int format, const std::string& path)
      : data_(data), pos_(offset), format_(format), path_(path) {}

  double Read(Type type, const char* where) {
    if (format_ == 0) return ReadAscii(where);
    const int size = SizeOf(type);
    if (pos_ + size > data_.size()) Truncated(where);
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + pos_, size);
    pos_ += size;
    const bool swap = (format_ == 2) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(bytes, bytes + size);
    return Decode(type, bytes);
  }

 private:
  static double Decode(Type type, const unsigned char* b) {
    switch (type) {
      case Type::kInt8: return static_cast<std::int8_t>(b[0]);
      case Type::kUint8: return b[0];
      case Type::kInt16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::kUint16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::kInt32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::kUint32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::kFloat32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::kFloat64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

  double ReadAscii(const char* where) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size()) Truncated(where);
    const char* begin = data_.data() + pos_;
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    if (end == begin) {
      throw BadInput(path_ + ": not a number in " + where + " of the PLY body: '" +
                     data_.substr(pos_, std::min<std::size_t>(16, data_.size() - pos_)) + "'");
    }
    pos_ += end - begin;
    return value;
  }

  [[noreturn]] void Truncated(const char* where) const {
    throw BadInput(path_ + ": the PLY file ends early, in " + where +
                   " (truncated? the header promises more data)");
  }

  const std::string& data_;
  std::size_t pos_;
  int format_;  // 0 ascii, 1 little-endian, 2 big-endian
  const std::string& path_;
};

struct Header {
  int format = 0;
  std::vector<Element> elements;
  std::size_t body = 0;  // offset of the first byte after end_header
};

Header ParseHeader(const std::string& data, const std::string& path) {
  if (data.compare(0, 3, "ply") != 0 || (data.size() > 3 && data[3] != '\n' && data[3] != '\r')) {
    throw BadInput(path + ": not a PLY file (it does not start with 'ply')");
  }
  const std::size_t end = data.find("end_header");
  if (end == std::string::npos) throw BadInput(path + ": the PLY header has no end_header");
  Header header;
  header.body = data.find('\n', end);
  header.body = header.body == std::string::npos ? data.size() : header.body + 1;
  std::istringstream lines(data.substr(0, end));
  std::string line;
  bool has_format = false;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string f;
      words >> f;
      has_format = true;
      if (f == "ascii") header.format = 0;
      else if (f == "binary_little_endian") header.format = 1;
      else if (f == "binary_big_endian") header.format = 2;
      else throw BadInput(path + ": unknown PLY format '" + f + "'");
    } else if (key == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (count < 0) throw BadInput(path + ": bad PLY element line '" + line + "'");
      e.count = static_cast<std::size_t>(count);
      header.elements.push_back(e);
    } else if (key == "property") {
      if (header.elements.empty()) throw BadInput(path + ": PLY property before any element");
      Property p;
      std::string type;
      words >> type;
      bool ok = true;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        p.is_list = true;
        ok = ParseType(count_type, p.count_type) && ParseType(item_type, p.type);
      } else {
        words >> p.name;
        ok = ParseType(type, p.type);
      }
      if (!ok || p.name.empty()) throw BadInput(path + ": bad PLY property line '" + line + "'");
      header.elements.back().properties.push_back(p);
    }
  }
  if (!has_format) throw BadInput(path + ": the PLY header has no format line");
  return header;
}

int IndexOf(const Element& e, const char* name) {
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    if (e.properties[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void ReadVertices(const Element& e, BodyReader& body, Model& model) {
  const int x = IndexOf(e, "x"), y = IndexOf(e, "y"), z = IndexOf(e, "z");
  if (x < 0 || y < 0 || z < 0) {
    throw BadInput(model.path + ": the PLY vertices have no x, y, z properties");
  }
  const int r = IndexOf(e, "red"), g = IndexOf(e, "green"), b = IndexOf(e, "blue");
  const bool colour = r >= 0 && g >= 0 && b >= 0;
  model.vertices.resize(e.count);
  if (colour) model.colours.resize(e.count);
  std::vector<double> values(e.properties.size());
  for (std::size_t i = 0; i < e.count; ++i) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (p.is_list) {
        const auto n = static_cast<long long>(body.Read(p.count_type, "a vertex"));
        for (long long j = 0; j < n; ++j) body.Read(p.type, "a vertex");
        continue;
      }
      values[k] = body.Read(p.type, "a vertex");
    }
    model.vertices[i] = {values[x], values[y], values[z]};
    if (colour) {
      const float unit = e.properties[r].type == Type::kFloat32 ||
                                 e.properties[r].type == Type::kFloat64
                             ? 1.f
                             : 1.f / 255.f;
      model.colours[i] = Eigen::Vector3f(values[r], values[g], values[b]) * unit;
    }
  }
}

void ReadFaces(const Element& e, BodyReader& body, Model& model) {
  int list = IndexOf(e, "vertex_indices");
  if (list < 0) list = IndexOf(e, "vertex_index");
  if (list < 0 || !e.properties[list].is_list) {
    throw BadInput(model.path + ": the PLY faces have no vertex_indices list");
  }
  std::vector<int> polygon;
  model.faces.reserve(e.count);
  for (std::size_t i = 0; i < e.count; ++i) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      const long long n = p.is_list ? static_cast<long long>(body.Read(p.count_type, "a face")) : 1;
      if (static_cast<int>(k) == list) polygon.clear();
      for (long long j = 0; j < n; ++j) {
        const double v = body.Read(p.type, "a face");
        if (static_cast<int>(k) == list) polygon.push_back(static_cast<int>(v));
      }
    }
    if (polygon.size() < 3) {
      throw BadInput(model.path + ": face " + std::to_string(i) + " has fewer than 3 vertices");
    }
    for (std::size_t j = 1; j + 1 < polygon.size(); ++j) {
      model.faces.emplace_back(polygon[0], polygon[j], polygon[j + 1]);
    }
  }
}

void SkipElement(const Element& e, BodyReader& body) {
  for (std::size_t i = 0; i < e.count; ++i) {
    for (const Property& p : e.properties) {
      const long long n = p.is_list ? static_cast<long long>(body.Read(p.count_type, "an element")) : 1;
      for (long long j = 0; j < n; ++j) body.Read(p.type, "an element");
    }
  }
}

template <typename T>
void Append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

Model ReadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Header header = ParseHeader(data, path);
  Model model;
  model.path = path;
  BodyReader body(data, header.body, header.format, path);
  for (const Element& e : header.elements) {
    if (e.name == "vertex") ReadVertices(e, body, model);
    else if (e.name == "face") ReadFaces(e, body, model);
    else SkipElement(e, body);
  }
  return model;
}

void WritePly(const std::string& path, const Model& model,
              const std::vector<std::string>& comments) {
  std::string out = "ply\nformat binary_little_endian 1.0\n";
  for (const auto& c : comments) out += "comment " + c + "\n";
  out += "element vertex " + std::to_string(model.vertices.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (model.HasColour()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(model.faces.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + model.vertices.size() * 15 + model.faces.size() * 13);
  for (std::size_t i = 0; i < model.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) Append(out, static_cast<float>(model.vertices[i][k]));
    if (!model.HasColour()) continue;
    for (int k = 0; k < 3; ++k) {
      const float c = std::clamp(model.colours[i][k], 0.f, 1.f);
      Append(out, static_cast<std::uint8_t>(std::lround(c * 255)));
    }
  }
  for (const auto& f : model.faces) {
    Append(out, static_cast<std::uint8_t>(3));
    for (int k = 0; k < 3; ++k) Append(out, static_cast<std::int32_t>(f[k]));
  }
  WriteFileAtomic(path, out);
}

}  // namespace benthic
