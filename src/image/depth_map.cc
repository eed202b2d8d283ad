#include "benthic/image/depth_map.h"

#include <string_view>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/image/image.h"
#include "binary_io.h"

namespace benthic {
namespace {

constexpr std::string_view kMagic = "benthic depthmap";
constexpr std::uint32_t kDepth = 1, kNormals = 2, kConfidence = 4;
constexpr std::uint32_t kMaxSide = 1u << 20;  // a sanity bound on width and height

std::size_t PixelCount(const DepthMap& map) {
  return static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height);
}

void CheckSizes(const DepthMap& map) {
  const std::size_t n = PixelCount(map);
  Ensure(map.width > 0 && map.height > 0, "WriteDepthMap: an empty depth map");
  Ensure(map.depth.size() == n, "WriteDepthMap: depth is not width x height");
  Ensure(map.normals.empty() || map.normals.size() == 3 * n,
         "WriteDepthMap: normals are not 3 x width x height");
  Ensure(map.confidence.empty() || map.confidence.size() == n,
         "WriteDepthMap: confidence is not width x height");
}

// The header after the magic and version: size, contents and whose map it is.
void ReadHeader(binary_io::Reader& in, const std::string& path, DepthMap& map,
                std::uint32_t& flags) {
  const std::uint32_t width = in.U32("header"), height = in.U32("header");
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    throw BadInput(path + ": a depth map of " + std::to_string(width) + " x " +
                   std::to_string(height) + " pixels: the header is damaged");
  }
  map.width = static_cast<int>(width);
  map.height = static_cast<int>(height);
  flags = in.U32("header");
  if (flags & ~(kDepth | kNormals | kConfidence)) {
    throw BadInput(path + ": content flags " + std::to_string(flags) +
                   " name contents this benthic does not know (version 1 has depth 1, normals 2, "
                   "confidence 4)");
  }
  if (!(flags & kDepth)) {
    throw BadInput(path + ": the depth map holds no depth (content flags " + std::to_string(flags) + ")");
  }
  map.image_id = ImageId(in.I64("header"));
  map.depth_min = in.F32("header");
  map.depth_max = in.F32("header");
  const std::uint32_t name_length = in.U32("header");
  map.image_name = std::string(in.Bytes(name_length, "image name"));
}

}  // namespace

void WriteDepthMap(const std::string& path, const DepthMap& map) {
  CheckSizes(map);
  using namespace binary_io;
  std::string out(kMagic);
  AppendU32(out, kDepthMapVersion);
  AppendU32(out, static_cast<std::uint32_t>(map.width));
  AppendU32(out, static_cast<std::uint32_t>(map.height));
  AppendU32(out, kDepth | (map.HasNormals() ? kNormals : 0) | (map.HasConfidence() ? kConfidence : 0));
  AppendI64(out, map.image_id.value);
  AppendF32(out, map.depth_min);
  AppendF32(out, map.depth_max);
  AppendU32(out, static_cast<std::uint32_t>(map.image_name.size()));
  out += map.image_name;
  AppendFloats(out, map.depth);
  AppendFloats(out, map.normals);
  AppendFloats(out, map.confidence);
  WriteFileAtomic(path, out);
}

DepthMap ReadDepthMap(const std::string& path) {
  const std::string bytes = binary_io::ReadBytes(path);
  if (bytes.size() < kMagic.size() || std::string_view(bytes).substr(0, kMagic.size()) != kMagic) {
    throw BadInput(path + ": not a benthic depth map (it does not start with \"" +
                   std::string(kMagic) + "\")");
  }
  binary_io::Reader in(std::string_view(bytes).substr(kMagic.size()), path);
  const std::uint32_t version = in.U32("header");
  if (version > kDepthMapVersion) {
    throw BadInput(path + ": depth map format version " + std::to_string(version) +
                   " is newer than this benthic reads (" + std::to_string(kDepthMapVersion) +
                   "); use a newer benthic");
  }
  if (version == 0) {
    throw BadInput(path + ": depth map format version 0 does not exist: the header is damaged");
  }
  DepthMap map;
  std::uint32_t flags = 0;
  ReadHeader(in, path, map, flags);
  const std::size_t n = PixelCount(map);
  map.depth = in.Floats(n, "depth");
  if (flags & kNormals) map.normals = in.Floats(3 * n, "normals");
  if (flags & kConfidence) map.confidence = in.Floats(n, "confidence");
  if (in.Left() != 0) {
    throw BadInput(path + ": " + std::to_string(in.Left()) +
                   " bytes after the depth map's last array: the file is damaged");
  }
  return map;
}

DepthMap ReadDepthImage(const std::string& path) {
  Image image = ReadImage(path);
  if (image.Channels() != 1) {
    throw BadInput(path + ": a depth image has one channel, this one has " +
                   std::to_string(image.Channels()));
  }
  DepthMap map;
  map.width = image.Width();
  map.height = image.Height();
  map.depth = std::move(image.Pixels());
  return map;
}

}  // namespace benthic
