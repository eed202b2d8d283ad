#pragma once
// The one place images are opened and decoded (internal to the image module). OpenImageIO's
// readers report a damaged file as an error, but some throw instead: 2.4's BMP reader lets
// std::length_error out of a damaged run-length-encoded image (the image fuzzer's). Both reach
// the caller as BadInput naming the file.
#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>

namespace benthic {

// The file's reader, its header read; BadInput when the file is missing or no reader takes it.
std::unique_ptr<OIIO::ImageInput> OpenImageInput(const std::string& path);

// Every pixel of the first subimage, in `type`, into `pixels` (the spec's size and channels);
// BadInput when the data is damaged or truncated. The reader is closed.
void ReadAllPixels(OIIO::ImageInput& in, const std::string& path, OIIO::TypeDesc type,
                   void* pixels);

}  // namespace benthic
