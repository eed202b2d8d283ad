#pragma once
// The depth map of one image, with optional normals and confidence, and benthic's file for it:
// the exchange format of benthic's dense stage (multi-view stereo writes it, filtering and
// fusion read it). It says what it holds and whose it is, unlike COLMAP's bare arrays, which
// benthic writes too, as an export for COLMAP's tools (image/colmap_depth_map.h).
//
// Pixels are rows top to bottom, pixel (x, y) at index y * width + x; its value is the one at
// its centre, COLMAP's (x + 0.5, y + 0.5) (image/sampling.h samples between them).
//
// File format, version 1; every number little-endian:
//   offset  bytes   type     field
//   0       16      char     magic "benthic depthmap" (no terminator)
//   16      4       uint32   format version (1)
//   20      4       uint32   width (> 0)
//   24      4       uint32   height (> 0)
//   28      4       uint32   content flags: 1 depth (always set), 2 normals, 4 confidence;
//                            no other bit is defined in version 1
//   32      8       int64    image id in the project's database (-1: not known)
//   40      4       float32  depth_min (metres; the range the depths were searched in,
//   44      4       float32  depth_max  0 and 0 when not known)
//   48      4       uint32   n, the length of the image name
//   52      n       char     the image name (UTF-8, as the database's images.name), no terminator
//   then the arrays the flags name, in this order, float32 each:
//           4 w h   depth: metres along the camera's optical axis (z); NaN where there is none
//           12 w h  normals: x y z per pixel, interleaved, camera coordinates, unit length;
//                   NaN where there is no depth
//           4 w h   confidence: per pixel, as the stage that wrote it defines (e.g. in [0, 1])
// and the file ends. ReadDepthMap refuses another magic, a newer version, undefined flags, a
// map without depth, and a file shorter or longer than its header says, with a BadInput naming
// the file; an older version will be migrated in ReadDepthMap, the one reader.
//
// benthic-synth's ground truth (gt/depth/<frame>.tif) is a one-channel float32 TIFF of the
// depths alone (NaN: none), written through image/image_io.h; ReadDepthImage reads it.
#include <cstdint>
#include <string>
#include <vector>

#include "benthic/core/ids.h"

namespace benthic {

inline constexpr std::uint32_t kDepthMapVersion = 1;

struct DepthMap {
  int width = 0;
  int height = 0;
  std::vector<float> depth;                // width * height, metres along the axis; NaN: none
  std::vector<float> normals = {};         // empty, or 3 * width * height (x y z per pixel)
  std::vector<float> confidence = {};      // empty, or width * height
  ImageId image_id = {};                   // the image it belongs to (not Valid(): not known)
  std::string image_name = {};             // that image's name ("" when not known)
  float depth_min = 0, depth_max = 0;      // the depth range searched (0, 0: not known)

  bool HasNormals() const { return !normals.empty(); }
  bool HasConfidence() const { return !confidence.empty(); }
};

// Writes `map` in benthic's format, atomically. Throws InternalError when its arrays do not
// have the sizes above, BadInput naming `path` when it cannot be written.
void WriteDepthMap(const std::string& path, const DepthMap& map);
// Reads benthic's format; throws BadInput naming `path` (missing, malformed, newer version).
DepthMap ReadDepthMap(const std::string& path);

// Reads a one-channel float image (benthic-synth's gt/depth TIFFs) as a depth map; throws
// BadInput naming `path` when it is missing, not an image, or has more than one channel.
DepthMap ReadDepthImage(const std::string& path);

}  // namespace benthic
