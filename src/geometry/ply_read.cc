// Reading PLY files (ascii, binary little- and big-endian) into columns; layout in ply.h.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"
#include "ply_types.h"

namespace benthic {
namespace {

using ply_detail::ParseType;
using ply_detail::SizeOf;

// Reads values from the body of a PLY file held in memory.
class BodyReader {
 public:
  BodyReader(const std::string& data, std::size_t offset, PlyFormat format,
             const std::string& path)
      : data_(data), pos_(offset), format_(format), path_(path) {}

  std::size_t Remaining() const { return data_.size() - std::min(pos_, data_.size()); }
  // True when only whitespace (ascii) or nothing (binary) is left.
  bool AtEnd() const {
    if (format_ != PlyFormat::kAscii) return Remaining() == 0;
    for (std::size_t i = pos_; i < data_.size(); ++i) {
      if (!std::isspace(static_cast<unsigned char>(data_[i]))) return false;
    }
    return true;
  }

  double Read(PlyType type, const char* where) {
    if (format_ == PlyFormat::kAscii) return ReadAscii(where);
    const int size = SizeOf(type);
    if (pos_ + size > data_.size()) Truncated(where);
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + pos_, size);
    pos_ += size;
    const bool big = format_ == PlyFormat::kBinaryBigEndian;
    if (big == (std::endian::native == std::endian::little)) std::reverse(bytes, bytes + size);
    return Decode(type, bytes);
  }

 private:
  static double Decode(PlyType type, const unsigned char* b) {
    switch (type) {
      case PlyType::kInt8: return static_cast<std::int8_t>(b[0]);
      case PlyType::kUint8: return b[0];
      case PlyType::kInt16: return Load<std::int16_t>(b);
      case PlyType::kUint16: return Load<std::uint16_t>(b);
      case PlyType::kInt32: return Load<std::int32_t>(b);
      case PlyType::kUint32: return Load<std::uint32_t>(b);
      case PlyType::kFloat32: return Load<float>(b);
      case PlyType::kFloat64: return Load<double>(b);
    }
    return 0;
  }
  template <typename T>
  static double Load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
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
  PlyFormat format_;
  const std::string& path_;
};

void ParseFormat(std::istringstream& words, const std::string& path, PlyData& ply) {
  std::string f, version;
  words >> f >> version;
  if (f == "ascii") ply.format = PlyFormat::kAscii;
  else if (f == "binary_little_endian") ply.format = PlyFormat::kBinaryLittleEndian;
  else if (f == "binary_big_endian") ply.format = PlyFormat::kBinaryBigEndian;
  else throw BadInput(path + ": unknown PLY format '" + f + "'");
  if (version != "1.0") {
    throw BadInput(path + ": PLY format version '" + version + "': only 1.0 exists");
  }
}

// An element line's count: a whole number, at least 0.
std::size_t ParseCount(std::istringstream& words, const std::string& line,
                       const std::string& path) {
  std::string text;
  words >> text;
  std::size_t used = 0;
  long long count = -1;
  try {
    count = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || count < 0) {
    throw BadInput(path + ": bad PLY element line '" + line + "' (the count must be a whole "
                   "number)");
  }
  return static_cast<std::size_t>(count);
}

PlyProperty ParseProperty(std::istringstream& words, const std::string& line,
                          const std::string& path) {
  PlyProperty p;
  std::string type;
  words >> type;
  bool ok = true;
  if (type == "list") {
    std::string count_type, item_type;
    words >> count_type >> item_type >> p.name;
    PlyType count = PlyType::kUint8;
    ok = ParseType(count_type, count) && ParseType(item_type, p.type);
    p.list_count = count;
  } else {
    words >> p.name;
    ok = ParseType(type, p.type);
  }
  if (!ok || p.name.empty()) throw BadInput(path + ": bad PLY property line '" + line + "'");
  return p;
}

// Parses the header; returns the offset of the first byte after end_header.
std::size_t ParseHeader(const std::string& data, const std::string& path, PlyData& ply) {
  if (data.compare(0, 3, "ply") != 0 || (data.size() > 3 && data[3] != '\n' && data[3] != '\r')) {
    throw BadInput(path + ": not a PLY file (it does not start with 'ply')");
  }
  const std::size_t end = data.find("end_header");
  if (end == std::string::npos) throw BadInput(path + ": the PLY header has no end_header");
  const std::size_t newline = data.find('\n', end);
  std::istringstream lines(data.substr(0, end));
  std::string line;
  bool has_format = false;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      ParseFormat(words, path, ply);
      has_format = true;
    } else if (key == "comment") {
      std::string text;
      std::getline(words >> std::ws, text);
      if (!text.empty() && text.back() == '\r') text.pop_back();
      ply.comments.push_back(text);
    } else if (key == "element") {
      PlyElement e;
      words >> e.name;
      e.count = ParseCount(words, line, path);
      ply.elements.push_back(e);
    } else if (key == "property") {
      if (ply.elements.empty()) throw BadInput(path + ": PLY property before any element");
      ply.elements.back().properties.push_back(ParseProperty(words, line, path));
    } else if (!key.empty() && key != "ply" && key != "obj_info") {
      // The PLY header's words are ply, format, comment, obj_info, element, property and
      // end_header; anything else is a damaged header, not something to skip.
      if (!line.empty() && line.back() == '\r') line.pop_back();
      throw BadInput(path + ": bad PLY header line '" + line + "' (not format, comment, "
                     "obj_info, element or property)");
    }
  }
  if (!has_format) throw BadInput(path + ": the PLY header has no format line");
  return newline == std::string::npos ? data.size() : newline + 1;
}

// The fewest bytes a row of `e` takes: its scalars and list counts (binary), or one character
// and one separator for each of them (ascii).
std::size_t MinRowBytes(const PlyElement& e, PlyFormat format) {
  std::size_t bytes = 0;
  for (const PlyProperty& p : e.properties) {
    bytes += format == PlyFormat::kAscii ? 2 : SizeOf(p.IsList() ? *p.list_count : p.type);
  }
  return bytes;
}

// Reads the rows of one element; `where` names a row in messages ("a vertex").
void ReadElement(PlyElement& e, BodyReader& body, PlyFormat format, const char* where) {
  // A count the bytes left cannot hold is refused before anything is allocated for it (a
  // header claiming 4e9 vertices ran out of memory).
  const std::size_t min_row = MinRowBytes(e, format);
  if (min_row > 0 && e.count > (body.Remaining() + 1) / min_row) {
    throw BadInput("the header declares " + std::to_string(e.count) + " of element '" + e.name +
                   "', at least " + std::to_string(min_row) + " bytes each, but only " +
                   std::to_string(body.Remaining()) + " bytes follow (truncated, or a wrong "
                   "count)");
  }
  // Rows without properties hold nothing: the count stands as declared, and nothing is read
  // (a header claiming 1e12 such rows kept the reader looping).
  if (e.properties.empty()) return;
  for (PlyProperty& p : e.properties) {
    if (!p.IsList()) p.values.reserve(e.count);
    else p.list_sizes.reserve(e.count);
  }
  for (std::size_t i = 0; i < e.count; ++i) {
    for (PlyProperty& p : e.properties) {
      if (!p.IsList()) {
        p.values.push_back(body.Read(p.type, where));
        continue;
      }
      const double n = body.Read(*p.list_count, where);
      if (!(n >= 0) || n > std::numeric_limits<std::uint32_t>::max()) {
        throw BadInput(std::string("a PLY list in ") + where + " has a bad item count " +
                       std::to_string(n));
      }
      p.list_sizes.push_back(static_cast<std::uint32_t>(n));
      for (std::uint32_t j = 0; j < p.list_sizes.back(); ++j) p.values.push_back(body.Read(p.type, where));
    }
  }
}

const char* RowName(const std::string& element) {
  if (element == "vertex") return "a vertex";
  if (element == "face") return "a face";
  return "an element";
}

}  // namespace

PlyData ReadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PlyData ply;
  const std::size_t body_offset = ParseHeader(data, path, ply);
  BodyReader body(data, body_offset, ply.format, path);
  for (PlyElement& e : ply.elements) {
    try {
      ReadElement(e, body, ply.format, RowName(e.name));
    } catch (const BadInput& error) {
      const std::string what = error.what();
      if (what.rfind(path, 0) == 0) throw;
      throw BadInput(path + ": " + what);
    }
  }
  if (!body.AtEnd()) {
    throw BadInput(path + ": the PLY file holds more data (" + std::to_string(body.Remaining()) +
                   " bytes) than its header declares: a wrong element count?");
  }
  return ply;
}

PlyData ReadPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  constexpr std::size_t kMaxHeader = 1 << 20;
  std::string header;
  for (std::string line; header.size() < kMaxHeader && std::getline(in, line);) {
    header += line + "\n";
    if (line.rfind("end_header", 0) == 0) break;
  }
  PlyData ply;
  ParseHeader(header, path, ply);
  return ply;
}

bool LooksLikePly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[3] = {};
  in.read(magic, 3);
  return in.gcount() == 3 && std::memcmp(magic, "ply", 3) == 0;
}

}  // namespace benthic
