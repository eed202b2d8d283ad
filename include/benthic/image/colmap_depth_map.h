#pragma once
// COLMAP's dense depth and normal maps (its workspace's stereo/depth_maps/<image>.<kind>.bin and
// stereo/normal_maps/<image>.<kind>.bin, kind "photometric" or "geometric"), which
// `colmap stereo_fusion`, `delaunay_mesher` and OpenMVS's COLMAP import read: benthic writes
// them as an export beside its own depth maps (image/depth_map.h), and reads them back.
//
// The format is COLMAP's array of floats (its mvs::Mat<float>), with no magic and no version:
//   a text header "WIDTH&HEIGHT&CHANNELS&" (decimal numbers, each followed by '&'), then
//   WIDTH * HEIGHT * CHANNELS float32 values, little-endian, one channel plane after the other
//   and each plane row by row: the value of channel c at pixel (x, y) is number
//   (c * HEIGHT + y) * WIDTH + x. (In numpy: fromfile, then reshape((WIDTH, HEIGHT, CHANNELS),
//   order="F"), i.e. column-major with the width first.)
// A depth map has 1 channel, depths in metres along the optical axis and 0 where there is none
// (COLMAP takes depth > 0 as valid); a normal map 3, the planes x, y, z of unit normals in camera
// coordinates, 0 0 0 where there is none.
//
// Writing turns benthic's NaN (none) into 0; reading turns depths <= 0 into NaN and leaves
// normals as they are. The reader refuses a malformed header, a wrong channel count, and a file
// shorter or longer than its header says, with a BadInput naming the file.
#include <string>

#include "benthic/image/depth_map.h"

namespace benthic {

// Write atomically; throw InternalError when `map`'s arrays have the wrong sizes (or, for the
// normal map, it has no normals), BadInput naming `path` when it cannot be written.
void WriteColmapDepthMap(const std::string& path, const DepthMap& map);
void WriteColmapNormalMap(const std::string& path, const DepthMap& map);

// A depth map with the depths of a COLMAP depth map (and nothing else known).
DepthMap ReadColmapDepthMap(const std::string& path);
// Sets `map.normals` from a COLMAP normal map of the same size; BadInput naming `path` when it
// is another size.
void ReadColmapNormalMap(const std::string& path, DepthMap& map);

}  // namespace benthic
