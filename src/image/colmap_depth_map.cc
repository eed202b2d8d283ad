#include "benthic/image/colmap_depth_map.h"

#include <cmath>
#include <limits>
#include <string_view>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "binary_io.h"

namespace benthic {
namespace {

constexpr std::size_t kMaxSide = 1u << 20;  // a sanity bound on each number of the header

// One COLMAP array: the size and the values in COLMAP's order (channel planes).
struct Array {
  std::size_t width = 0, height = 0, channels = 0;
  std::vector<float> values;
};

void WriteArray(const std::string& path, const Array& a) {
  std::string out = std::to_string(a.width) + "&" + std::to_string(a.height) + "&" +
                    std::to_string(a.channels) + "&";
  binary_io::AppendFloats(out, a.values);
  WriteFileAtomic(path, out);
}

// A header number and its '&'; `at` moves past them.
std::size_t HeaderNumber(std::string_view bytes, std::size_t& at, const std::string& path) {
  std::size_t value = 0, digits = 0;
  while (at < bytes.size() && bytes[at] >= '0' && bytes[at] <= '9' && digits < 8) {
    value = 10 * value + static_cast<std::size_t>(bytes[at] - '0');
    ++at;
    ++digits;
  }
  if (digits == 0 || at >= bytes.size() || bytes[at] != '&' || value == 0 || value > kMaxSide) {
    throw BadInput(path + ": not a COLMAP depth or normal map (its header is not "
                   "\"WIDTH&HEIGHT&CHANNELS&\" with positive numbers)");
  }
  ++at;
  return value;
}

Array ReadArray(const std::string& path, std::size_t channels, const char* kind) {
  const std::string bytes = binary_io::ReadBytes(path);
  std::size_t at = 0;
  Array a;
  a.width = HeaderNumber(bytes, at, path);
  a.height = HeaderNumber(bytes, at, path);
  a.channels = HeaderNumber(bytes, at, path);
  if (a.channels != channels) {
    throw BadInput(path + ": a COLMAP " + kind + " has " + std::to_string(channels) +
                   " channel(s), this file has " + std::to_string(a.channels));
  }
  binary_io::Reader in(std::string_view(bytes).substr(at), path);
  a.values = in.Floats(a.width * a.height * a.channels, "values");
  if (in.Left() != 0) {
    throw BadInput(path + ": " + std::to_string(in.Left()) + " bytes after the " +
                   std::to_string(a.width) + " x " + std::to_string(a.height) + " x " +
                   std::to_string(a.channels) + " values its header announces");
  }
  return a;
}

std::size_t PixelCount(const DepthMap& map) {
  Ensure(map.width > 0 && map.height > 0, "COLMAP depth map: an empty depth map");
  const std::size_t n = static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
  Ensure(map.depth.size() == n, "COLMAP depth map: depth is not width x height");
  return n;
}

}  // namespace

void WriteColmapDepthMap(const std::string& path, const DepthMap& map) {
  const std::size_t n = PixelCount(map);
  Array a{static_cast<std::size_t>(map.width), static_cast<std::size_t>(map.height), 1, {}};
  a.values.resize(n);
  for (std::size_t i = 0; i < n; ++i) a.values[i] = std::isfinite(map.depth[i]) ? map.depth[i] : 0.0f;
  WriteArray(path, a);
}

void WriteColmapNormalMap(const std::string& path, const DepthMap& map) {
  const std::size_t n = PixelCount(map);
  Ensure(map.normals.size() == 3 * n, "WriteColmapNormalMap: the depth map has no normals");
  Array a{static_cast<std::size_t>(map.width), static_cast<std::size_t>(map.height), 3, {}};
  a.values.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      const float v = map.normals[3 * i + c];
      a.values[c * n + i] = std::isfinite(v) ? v : 0.0f;
    }
  }
  WriteArray(path, a);
}

DepthMap ReadColmapDepthMap(const std::string& path) {
  Array a = ReadArray(path, 1, "depth map");
  DepthMap map;
  map.width = static_cast<int>(a.width);
  map.height = static_cast<int>(a.height);
  map.depth = std::move(a.values);
  for (float& d : map.depth) {
    if (!(d > 0)) d = std::numeric_limits<float>::quiet_NaN();
  }
  return map;
}

void ReadColmapNormalMap(const std::string& path, DepthMap& map) {
  const Array a = ReadArray(path, 3, "normal map");
  if (a.width != static_cast<std::size_t>(map.width) || a.height != static_cast<std::size_t>(map.height)) {
    throw BadInput(path + ": a normal map of " + std::to_string(a.width) + " x " +
                   std::to_string(a.height) + " pixels for a depth map of " +
                   std::to_string(map.width) + " x " + std::to_string(map.height));
  }
  const std::size_t n = a.width * a.height;
  map.normals.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) map.normals[3 * i + c] = a.values[c * n + i];
  }
}

}  // namespace benthic
