#pragma once
// What colmap_model.cc, colmap_text.cc and colmap_binary.cc share (internal to the model module).
#include <string>

#include "benthic/core/ids.h"

namespace benthic::colmap_detail {

// The end of every message that refuses a camera model.
inline constexpr const char* kSupportedModels =
    "benthic reads PINHOLE, OPENCV and FULL_OPENCV, and SIMPLE_PINHOLE, SIMPLE_RADIAL and RADIAL "
    "as OPENCV";

}  // namespace benthic::colmap_detail
