#include "harness.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <typeinfo>

#include <spdlog/spdlog.h>

#include "benthic/core/error.h"

namespace benthic::fuzz {
namespace {

std::string MakeScratchDir() {
  const char* tmp = std::getenv("TMPDIR");
  std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/benthic-fuzz-" +
                    std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

// The readers' log lines (a calibration without an image size says so) would cost more than
// the reading; BENTHIC_FUZZ_LOG=1 keeps them.
const bool kQuiet = [] {
  if (!std::getenv("BENTHIC_FUZZ_LOG")) spdlog::set_level(spdlog::level::off);
  return true;
}();

void RemoveScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(ScratchDir(), ignored);
}

}  // namespace

const std::string& ScratchDir() {
  // Never destroyed, so that the exit handler that removes the folder can still name it.
  static const std::string* dir = [] {
    auto* made = new std::string(MakeScratchDir());
    std::atexit(RemoveScratchDir);
    return made;
  }();
  return *dir;
}

std::string WriteInput(std::string_view bytes, const std::string& name) {
  const std::string path = ScratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

std::vector<std::string_view> Split(std::string_view bytes, std::size_t parts) {
  std::vector<std::string_view> pieces;
  while (pieces.size() + 1 < parts) {
    const std::size_t at = bytes.find(kSeparator);
    if (at == std::string_view::npos) break;
    pieces.push_back(bytes.substr(0, at));
    bytes.remove_prefix(at + kSeparator.size());
  }
  pieces.push_back(bytes);
  pieces.resize(parts);
  return pieces;
}

void Guard(const char* target, void (*read)(std::string_view bytes), std::string_view bytes) {
  try {
    read(bytes);
  } catch (const BadInput&) {
    // The reader's answer to a malformed file.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz %s: %s escaped the reader: %s\n", target, typeid(e).name(),
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz %s: a non-standard exception escaped the reader\n", target);
    std::abort();
  }
}

}  // namespace benthic::fuzz
