#include "benthic/init/image_list.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/image/image_probe.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

bool IsGlob(const std::string& text) { return text.find_first_of("*?[") != std::string::npos; }

}  // namespace

std::vector<std::string> ListImages(const std::string& spec, const std::string& option) {
  if (spec.empty()) throw BadInput(option + " is empty");
  const fs::path given(spec);
  const bool glob = IsGlob(given.filename().string());
  const fs::path dir = glob ? (given.parent_path().empty() ? fs::path(".") : given.parent_path())
                            : given;
  if (IsGlob(dir.string())) {
    throw BadInput(option + " '" + spec + "': a glob may only be in the file name, not the folder");
  }
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw BadInput(option + " '" + spec + "': no such folder " + dir.string());
  }
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string name = entry.path().filename().string();
    const bool take = glob ? fnmatch(given.filename().c_str(), name.c_str(), 0) == 0
                           : HasImageExtension(name);
    if (take) out.push_back(fs::absolute(entry.path()).lexically_normal().string());
  }
  if (ec) throw BadInput(option + " '" + spec + "': cannot list the folder: " + ec.message());
  if (out.empty()) {
    throw BadInput(option + " '" + spec + "': " +
                   (glob ? "no file matches" : "no images (.jpg .png .tif ...) in the folder"));
  }
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    return fs::path(a).filename() < fs::path(b).filename() ||
           (fs::path(a).filename() == fs::path(b).filename() && a < b);
  });
  return out;
}

std::string CommonRoot(const std::vector<std::string>& paths) {
  Ensure(!paths.empty(), "CommonRoot of no paths");
  fs::path root = fs::path(paths.front()).parent_path();
  for (const auto& p : paths) {
    const fs::path dir = fs::path(p).parent_path();
    fs::path common;
    auto a = root.begin(), b = dir.begin();
    for (; a != root.end() && b != dir.end() && *a == *b; ++a, ++b) common /= *a;
    root = common;
  }
  return root.string();
}

std::string RelativeName(const std::string& path, const std::string& root) {
  return fs::path(path).lexically_relative(root).generic_string();
}

}  // namespace benthic
