// Writing PLY files from columns (ascii or binary, either byte order); layout in ply.h.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numeric>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"
#include "ply_types.h"

namespace benthic {
namespace {

using ply_detail::TypeName;

template <typename T>
T Narrow(double value) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(value);
  } else {
    Ensure(!std::isnan(value), "PLY: NaN written into an integer property");
    const double lo = static_cast<double>(std::numeric_limits<T>::min());
    const double hi = static_cast<double>(std::numeric_limits<T>::max());
    return static_cast<T>(std::clamp(std::nearbyint(value), lo, hi));
  }
}

class BodyWriter {
 public:
  BodyWriter(PlyFormat format, std::string& out) : format_(format), out_(out) {}

  void Write(PlyType type, double value) {
    switch (type) {
      case PlyType::kInt8: return Put(Narrow<std::int8_t>(value));
      case PlyType::kUint8: return Put(Narrow<std::uint8_t>(value));
      case PlyType::kInt16: return Put(Narrow<std::int16_t>(value));
      case PlyType::kUint16: return Put(Narrow<std::uint16_t>(value));
      case PlyType::kInt32: return Put(Narrow<std::int32_t>(value));
      case PlyType::kUint32: return Put(Narrow<std::uint32_t>(value));
      case PlyType::kFloat32: return Put(Narrow<float>(value));
      case PlyType::kFloat64: return Put(value);
    }
  }
  // Ends a row: a newline in ascii.
  void EndRow() {
    if (format_ != PlyFormat::kAscii) return;
    if (!out_.empty() && out_.back() == ' ') out_.back() = '\n';
    else out_ += '\n';
  }

 private:
  template <typename T>
  void Put(T value) {
    if (format_ == PlyFormat::kAscii) {
      char buffer[32];
      // A float as the shortest text of its exact double value: read back as a double, it is
      // that float again, to the last bit.
      char* end = nullptr;
      if constexpr (std::is_floating_point_v<T>) {
        end = std::to_chars(buffer, buffer + sizeof buffer, double{value}).ptr;
      } else {
        end = std::to_chars(buffer, buffer + sizeof buffer, +value).ptr;
      }
      out_.append(buffer, end);
      out_ += ' ';
      return;
    }
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    const bool big = format_ == PlyFormat::kBinaryBigEndian;
    if (big == (std::endian::native == std::endian::little)) std::reverse(bytes, bytes + sizeof(T));
    out_.append(bytes, sizeof(T));
  }

  PlyFormat format_;
  std::string& out_;
};

const char* FormatName(PlyFormat format) {
  switch (format) {
    case PlyFormat::kAscii: return "ascii";
    case PlyFormat::kBinaryLittleEndian: return "binary_little_endian";
    case PlyFormat::kBinaryBigEndian: return "binary_big_endian";
  }
  return "";
}

std::string Header(const PlyData& ply) {
  std::string out = "ply\nformat ";
  out += FormatName(ply.format);
  out += " 1.0\n";
  for (const std::string& c : ply.comments) out += "comment " + c + "\n";
  for (const PlyElement& e : ply.elements) {
    out += "element " + e.name + " " + std::to_string(e.count) + "\n";
    for (const PlyProperty& p : e.properties) {
      out += "property ";
      if (p.IsList()) out += std::string("list ") + TypeName(*p.list_count) + " ";
      out += TypeName(p.type) + (" " + p.name) + "\n";
    }
  }
  return out + "end_header\n";
}

// The largest list length a count of `type` can state.
double LargestCount(PlyType type) {
  switch (type) {
    case PlyType::kInt8: return 127;
    case PlyType::kUint8: return 255;
    case PlyType::kInt16: return 32767;
    case PlyType::kUint16: return 65535;
    case PlyType::kInt32: return 2147483647.0;
    case PlyType::kUint32: return 4294967295.0;
    case PlyType::kFloat32: return 16777216.0;  // 2^24: every count up to it is exact
    case PlyType::kFloat64: return 4294967295.0;
  }
  return 0;
}

// InternalError when a column does not match its element's row count, or a list is longer
// than its count type can say.
void CheckColumns(const PlyElement& e) {
  for (const PlyProperty& p : e.properties) {
    const std::size_t items =
        p.IsList() ? std::accumulate(p.list_sizes.begin(), p.list_sizes.end(), std::size_t{0})
                   : e.count;
    Ensure((!p.IsList() || p.list_sizes.size() == e.count) && p.values.size() == items,
           "PLY element " + e.name + ": property " + p.name + " does not match the row count " +
               std::to_string(e.count));
    if (!p.IsList()) continue;
    const double most = LargestCount(*p.list_count);
    for (const std::uint32_t n : p.list_sizes) {
      Ensure(n <= most, "PLY element " + e.name + ": a list of " + p.name + " has " +
                            std::to_string(n) + " items, more than its count type holds");
    }
  }
}

void WriteElement(const PlyElement& e, BodyWriter& body) {
  CheckColumns(e);
  if (e.properties.empty()) return;  // its rows hold nothing, however many the header declares
  std::vector<std::size_t> next(e.properties.size(), 0);  // the next item of each list
  for (std::size_t i = 0; i < e.count; ++i) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (!p.IsList()) {
        body.Write(p.type, p.values[i]);
        continue;
      }
      body.Write(*p.list_count, p.list_sizes[i]);
      for (std::uint32_t j = 0; j < p.list_sizes[i]; ++j) body.Write(p.type, p.values[next[k]++]);
    }
    body.EndRow();
  }
}

}  // namespace

void WritePly(const std::string& path, const PlyData& ply) {
  std::string out = Header(ply);
  std::size_t row_bytes = 0;
  for (const PlyElement& e : ply.elements) {
    for (const PlyProperty& p : e.properties) row_bytes += (p.IsList() ? 16 : 4) * e.count;
  }
  out.reserve(out.size() + row_bytes);
  BodyWriter body(ply.format, out);
  for (const PlyElement& e : ply.elements) WriteElement(e, body);
  WriteFileAtomic(path, out);
}

}  // namespace benthic
