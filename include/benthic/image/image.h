#pragma once
// An image in memory for stages that change pixels (benthic-colour): float samples scaled to
// [0, 1], interleaved, plus what is needed to write it back as it came: the pixel type (8 or
// 16 bits stay 8 or 16 bits) and the metadata (EXIF and the rest), all through OpenImageIO.
#include <memory>
#include <string>
#include <vector>

#include "benthic/image/image_probe.h"

namespace benthic {

class Image {
 public:
  Image();
  ~Image();
  Image(Image&&) noexcept;
  Image& operator=(Image&&) noexcept;

  int Width() const { return width_; }
  int Height() const { return height_; }
  int Channels() const { return channels_; }
  int BitsPerSample() const;  // 8, 16, or 32 for float files
  std::vector<float>& Pixels() { return pixels_; }
  const std::vector<float>& Pixels() const { return pixels_; }
  // A metadata value as text ("" when absent), e.g. "Make" or "ExposureTime" (EXIF tags).
  std::string Metadata(const std::string& name) const;

 private:
  friend Image ReadImage(const std::string& path, const ExpectedSize* expected);
  friend void WriteImage(const std::string& path, const Image& image);
  struct Format;  // the OpenImageIO spec of the file it came from
  std::unique_ptr<Format> format_;
  int width_ = 0, height_ = 0, channels_ = 0;
  std::vector<float> pixels_;
};

// Decodes every pixel; throws BadInput naming `path` when the file is missing, not an image,
// damaged (a truncated JPEG, PNG or TIFF) or, with `expected`, not of that size (its camera's;
// image_probe.h), which is checked before any pixel is decoded.
Image ReadImage(const std::string& path, const ExpectedSize* expected = nullptr);
// An 8-bit grey image, rows top to bottom (what feature detection reads).
struct GreyImage8 {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels;  // width * height
};
// Decodes an image to 8-bit grey: RGB(A) by the Rec. 601 luma (0.299 R + 0.587 G + 0.114 B),
// grey images as they are, 16-bit data rounded to 8 bits. Throws BadInput like ReadImage.
GreyImage8 ReadGrey8(const std::string& path, const ExpectedSize* expected = nullptr);

// Writes with the pixel type and metadata it was read with, atomically; the format follows
// `path`'s extension. JPEG output uses the quality recorded in the input when there is one.
void WriteImage(const std::string& path, const Image& image);

}  // namespace benthic
