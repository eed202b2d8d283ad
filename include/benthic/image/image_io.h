#pragma once
// Writing images through OpenImageIO, atomically (a temporary file with the same extension,
// renamed into place). The format follows the extension: .png, .jpg, .tif, ...
#include <cstdint>
#include <string>

namespace benthic {

// 8-bit, `channels` interleaved, rows top to bottom. `jpeg_quality` applies to .jpg files.
void WriteImage8(const std::string& path, const std::uint8_t* pixels, int width, int height,
                 int channels, int jpeg_quality = 95);
// 32-bit float (e.g. a depth map in a .tif).
void WriteImageFloat(const std::string& path, const float* pixels, int width, int height,
                     int channels);

}  // namespace benthic
