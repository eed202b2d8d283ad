#include "benthic/image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <string_view>
#include <vector>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "oiio_write.h"

namespace benthic {
namespace {

// benthic's own outputs: JPEG at the given quality, TIFF zip-compressed at level 1, PNG at zlib
// level 1 with every row Sub-filtered. On a 1360 x 1024 survey image the PNG writes 2.4 times
// faster than at level 3 with libpng's adaptive filter choice, for a file 10 % larger.
void OutputDefaults(const std::string& format, OIIO::ImageSpec& spec, int jpeg_quality) {
  if (format == "jpeg") {
    spec.attribute("Compression", "jpeg:" + std::to_string(jpeg_quality));
    spec.attribute("jpeg:subsampling", "4:2:0");
  } else if (format == "tiff") {
    spec.attribute("Compression", "zip:1");  // half zip:6's time, files about 20 % larger
  } else if (format == "png") {
    spec.attribute("png:compressionLevel", 1);
    spec.attribute("png:filter", 0x10);  // PNG_FILTER_SUB
  }
}

void Write(const std::string& path, const void* pixels, int width, int height, int channels,
           OIIO::TypeDesc type, int jpeg_quality) {
  WriteAtomically(path, OIIO::ImageSpec(width, height, channels, type), type, pixels,
                  OutputDefaults, jpeg_quality);
}

}  // namespace

void WriteAtomically(const std::string& path, OIIO::ImageSpec spec, OIIO::TypeDesc pixel_type,
                     const void* pixels,
                     void (*defaults)(const std::string& format, OIIO::ImageSpec&, int),
                     int defaults_argument) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw BadInput(path + ": cannot write this image type (" + OIIO::geterror() + ")");
  const std::string format = out->format_name();
  if (defaults) defaults(format, spec, defaults_argument);
  if (format == "tiff" && !spec.find_attribute("DateTime")) spec.attribute("DateTime", "");
  // The codecs write into memory, and WriteFileAtomic checks every write to the disk: libpng
  // and libtiff ignore a full disk (a truncated file, reported as success), libjpeg ends the
  // process on it.
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  void* proxy = &memory;
  spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  Ensure(out->supports("ioproxy"), path + ": OpenImageIO's " + format + " writer cannot write "
                                   "into memory");
  if (!out->open(path, spec) || !out->write_image(pixel_type, pixels) || !out->close()) {
    throw BadInput(path + ": cannot write the image in this format (" + out->geterror() + ")");
  }
  WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()),
                                         bytes.size()));
}

void WriteImage8(const std::string& path, const std::uint8_t* pixels, int width, int height,
                 int channels, int jpeg_quality) {
  Write(path, pixels, width, height, channels, OIIO::TypeDesc::UINT8, jpeg_quality);
}

void WriteImageFloat(const std::string& path, const float* pixels, int width, int height,
                     int channels) {
  Write(path, pixels, width, height, channels, OIIO::TypeDesc::FLOAT, 95);
}

}  // namespace benthic
