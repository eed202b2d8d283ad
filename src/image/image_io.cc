#include "benthic/image/image_io.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"

namespace benthic {
namespace {

void Write(const std::string& path, const void* pixels, int width, int height, int channels,
           OIIO::TypeDesc type, int jpeg_quality) {
  const std::string temporary = TemporaryPathFor(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw BadInput(path + ": cannot write this image type (" + OIIO::geterror() + ")");
  OIIO::ImageSpec spec(width, height, channels, type);
  const std::string format = out->format_name();
  if (format == "jpeg") {
    spec.attribute("Compression", "jpeg:" + std::to_string(jpeg_quality));
    spec.attribute("jpeg:subsampling", "4:2:0");
  } else if (format == "tiff") {
    spec.attribute("Compression", "zip");
    // Without a DateTime of its own the TIFF writer stamps the current time, and the same input
    // would no longer give the same bytes.
    spec.attribute("DateTime", "");
  } else if (format == "png") {
    spec.attribute("png:compressionLevel", 3);  // most of the size gain for a fraction of the time
  }
  if (!out->open(temporary, spec) || !out->write_image(type, pixels) || !out->close()) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw BadInput(path + ": cannot write the image (" + out->geterror() + ")");
  }
  CommitTemporary(temporary, path);
}

}  // namespace

void WriteImage8(const std::string& path, const std::uint8_t* pixels, int width, int height,
                 int channels, int jpeg_quality) {
  Write(path, pixels, width, height, channels, OIIO::TypeDesc::UINT8, jpeg_quality);
}

void WriteImageFloat(const std::string& path, const float* pixels, int width, int height,
                     int channels) {
  Write(path, pixels, width, height, channels, OIIO::TypeDesc::FLOAT, 95);
}

}  // namespace benthic
