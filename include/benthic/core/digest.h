#pragma once
// Content digests recorded with each stage run, so that a later run can tell whether its inputs
// changed. 64-bit FNV-1a: fast and stable across platforms; it detects change, it is not a
// cryptographic hash.
#include <cstdint>
#include <string>
#include <string_view>

namespace benthic {

class Digest {
 public:
  Digest& Update(std::string_view bytes);
  Digest& Update(std::int64_t value);
  // Adds the file's bytes; throws BadInput naming the path when it cannot be read.
  Digest& UpdateFile(const std::string& path);
  // Adds a file's path, size and modification time: cheap, and it changes when the file does.
  Digest& UpdateFileStamp(const std::string& path);
  // "fnv1a64:" followed by 16 hex digits.
  std::string Hex() const;

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace benthic
