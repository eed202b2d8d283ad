#include "benthic/core/digest.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "benthic/core/error.h"

namespace benthic {

Digest& Digest::Update(std::string_view bytes) {
  for (const unsigned char c : bytes) {
    state_ ^= c;
    state_ *= 0x100000001b3ull;
  }
  return *this;
}

Digest& Digest::Update(std::int64_t value) {
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((value >> (8 * i)) & 0xff);
  return Update(std::string_view(bytes, 8));
}

Digest& Digest::UpdateFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot read the file");
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    Update(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())));
  }
  return *this;
}

Digest& Digest::UpdateFileStamp(const std::string& path) {
  std::error_code ec;
  Update(path);
  Update(static_cast<std::int64_t>(std::filesystem::file_size(path, ec)));
  return Update(static_cast<std::int64_t>(
      std::filesystem::last_write_time(path, ec).time_since_epoch().count()));
}

std::string Digest::Hex() const {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(state_));
  return std::string("fnv1a64:") + text;
}

}  // namespace benthic
