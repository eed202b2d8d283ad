#pragma once
// The one place images are written (internal to the image module): OpenImageIO picks the format
// from the extension and encodes into memory, WriteFileAtomic (core/atomic_file.h) writes the
// bytes beside the target, checking every write, and renames the file into place; a TIFF
// gets an empty DateTime unless it has one (otherwise the writer stamps the current time, and
// the same pixels would no longer give the same bytes).
#include <OpenImageIO/imageio.h>

#include <string>

namespace benthic {

// `spec` describes the file (its pixel type and metadata); `pixels` are of `pixel_type`, in
// `spec`'s size and channels. `defaults` is called with the format name ("png", "jpeg", ...)
// to add format-specific attributes.
void WriteAtomically(const std::string& path, OIIO::ImageSpec spec, OIIO::TypeDesc pixel_type,
                     const void* pixels,
                     void (*defaults)(const std::string& format, OIIO::ImageSpec&, int) = nullptr,
                     int defaults_argument = 0);

}  // namespace benthic
