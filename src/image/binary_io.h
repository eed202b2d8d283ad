#pragma once
// Binary files of the image module (depth maps): a file's bytes, and little-endian numbers
// appended to a string being written or read from a file's bytes with a cursor that throws
// BadInput naming the file when the bytes run out.
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "benthic/core/error.h"

namespace benthic::binary_io {

// The whole file; throws BadInput naming `path` when it cannot be opened or read.
inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot open the file (missing or unreadable)");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw BadInput(path + ": cannot read the file");
  return bytes;
}

template <typename U>
void AppendUnsigned(std::string& out, U value) {
  for (std::size_t i = 0; i < sizeof(U); ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

inline void AppendU32(std::string& out, std::uint32_t v) { AppendUnsigned(out, v); }
inline void AppendI64(std::string& out, std::int64_t v) {
  AppendUnsigned(out, static_cast<std::uint64_t>(v));
}
inline void AppendF32(std::string& out, float v) { AppendUnsigned(out, std::bit_cast<std::uint32_t>(v)); }

inline void AppendFloats(std::string& out, const std::vector<float>& values) {
  if constexpr (std::endian::native == std::endian::little) {
    out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
  } else {
    for (float v : values) AppendF32(out, v);
  }
}

// Reads numbers in order from `bytes`; `path` names the file in the messages.
class Reader {
 public:
  Reader(std::string_view bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}

  std::size_t Offset() const { return offset_; }
  std::size_t Left() const { return bytes_.size() - offset_; }

  std::string_view Bytes(std::size_t n, const char* what) {
    if (Left() < n) {
      throw BadInput(path_ + ": truncated: the file ends in its " + what + " (at byte " +
                     std::to_string(bytes_.size()) + ", " + std::to_string(n - Left()) +
                     " bytes short); write it again");
    }
    const std::string_view out = bytes_.substr(offset_, n);
    offset_ += n;
    return out;
  }
  std::uint32_t U32(const char* what) { return Unsigned<std::uint32_t>(what); }
  std::int64_t I64(const char* what) { return static_cast<std::int64_t>(Unsigned<std::uint64_t>(what)); }
  float F32(const char* what) { return std::bit_cast<float>(U32(what)); }
  std::vector<float> Floats(std::size_t n, const char* what) {
    const std::string_view raw = Bytes(n * sizeof(float), what);
    std::vector<float> out(n);
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out.data(), raw.data(), raw.size());
    } else {
      Reader r(raw, path_);
      for (float& v : out) v = r.F32(what);
    }
    return out;
  }

 private:
  template <typename U>
  U Unsigned(const char* what) {
    const std::string_view b = Bytes(sizeof(U), what);
    U v = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(static_cast<unsigned char>(b[i])) << (8 * i);
    return v;
  }

  std::string_view bytes_;
  std::string path_;
  std::size_t offset_ = 0;
};

}  // namespace benthic::binary_io
