#pragma once
// Reading image headers (and, on request, whole images) through OpenImageIO, to check the
// inputs of a project before anything is written.
#include <string>

namespace benthic {

struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::string format;     // OpenImageIO's format name: "jpeg", "png", "tiff", ...
  int bits_per_sample = 0;
};

enum class VerifyLevel {
  kHeader,  // read the header: type, size, channels
  kFull,    // also decode every pixel, which catches truncated and corrupt files
};

// Throws BadInput naming `path` when it is missing, not an image OpenImageIO can read, or (kFull)
// its pixels cannot all be decoded.
ImageInfo ProbeImage(const std::string& path, VerifyLevel level = VerifyLevel::kHeader);

// True for the file name extensions benthic treats as images (case-insensitive):
// .jpg .jpeg .png .tif .tiff .bmp .pgm .ppm .pnm .exr
bool HasImageExtension(const std::string& path);

}  // namespace benthic
