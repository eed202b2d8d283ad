#include "benthic/image/image.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "benthic/core/error.h"
#include "oiio_read.h"
#include "oiio_write.h"

namespace benthic {

struct Image::Format {
  OIIO::ImageSpec spec;
};

Image::Image() : format_(std::make_unique<Format>()) {}
Image::~Image() = default;
Image::Image(Image&&) noexcept = default;
Image& Image::operator=(Image&&) noexcept = default;

int Image::BitsPerSample() const { return static_cast<int>(format_->spec.format.size() * 8); }

std::string Image::Metadata(const std::string& name) const {
  return format_->spec.get_string_attribute(name);
}

namespace {

// Opens `path` and checks its header's size against `expected` (when given) before a pixel is
// decoded.
std::unique_ptr<OIIO::ImageInput> OpenImage(const std::string& path,
                                            const ExpectedSize* expected) {
  auto in = OpenImageInput(path);
  if (expected) CheckImageSize(path, in->spec().width, in->spec().height, *expected);
  CheckDecodable(path, in->spec().width, in->spec().height, in->spec().nchannels, sizeof(float));
  return in;
}

}  // namespace

GreyImage8 ReadGrey8(const std::string& path, const ExpectedSize* expected) {
  auto in = OpenImage(path, expected);
  const OIIO::ImageSpec& spec = in->spec();
  const int channels = spec.nchannels;
  const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
  std::vector<unsigned char> all(n * channels);
  ReadAllPixels(*in, path, OIIO::TypeDesc::UINT8, all.data());
  GreyImage8 grey{spec.width, spec.height, {}};
  if (channels < 3) {
    grey.pixels.resize(n);
    for (std::size_t i = 0; i < n; ++i) grey.pixels[i] = all[i * channels];
    return grey;
  }
  grey.pixels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char* p = &all[i * channels];
    // Rec. 601 weights in 1/1024ths, rounded.
    grey.pixels[i] = static_cast<unsigned char>((306 * p[0] + 601 * p[1] + 117 * p[2] + 512) >> 10);
  }
  return grey;
}

Image ReadImage(const std::string& path, const ExpectedSize* expected) {
  auto in = OpenImage(path, expected);
  Image image;
  image.format_->spec = in->spec();
  const OIIO::ImageSpec& spec = image.format_->spec;
  image.width_ = spec.width;
  image.height_ = spec.height;
  image.channels_ = spec.nchannels;
  image.pixels_.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  // Integer pixels convert to float in [0, 1] (OpenImageIO's rule), so 16-bit data keeps its
  // precision.
  ReadAllPixels(*in, path, OIIO::TypeDesc::FLOAT, image.pixels_.data());
  return image;
}

void WriteImage(const std::string& path, const Image& image) {
  OIIO::ImageSpec spec = image.format_->spec;  // pixel type and every metadata item
  if (spec.format != OIIO::TypeDesc::UINT8 && spec.format != OIIO::TypeDesc::UINT16 &&
      spec.format != OIIO::TypeDesc::FLOAT) {
    spec.set_format(OIIO::TypeDesc::UINT16);  // e.g. 32-bit integers: 16 bits are plenty
  }
  WriteAtomically(path, spec, OIIO::TypeDesc::FLOAT, image.pixels_.data());
}

}  // namespace benthic
