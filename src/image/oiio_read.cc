#include "oiio_read.h"

#include <exception>
#include <filesystem>

#include "benthic/core/error.h"

namespace benthic {
namespace {

std::string Trimmed(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message.empty() ? "unknown error" : message;
}

}  // namespace

std::unique_ptr<OIIO::ImageInput> OpenImageInput(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw BadInput(path + ": no such image file");
  std::unique_ptr<OIIO::ImageInput> in;
  try {
    in = OIIO::ImageInput::open(path);
  } catch (const std::exception& e) {
    throw BadInput(path + ": not a readable image (its reader failed: " + e.what() + ")");
  }
  if (!in) throw BadInput(path + ": not a readable image (" + Trimmed(OIIO::geterror()) + ")");
  return in;
}

void ReadAllPixels(OIIO::ImageInput& in, const std::string& path, OIIO::TypeDesc type,
                   void* pixels) {
  bool ok = false;
  try {
    ok = in.read_image(0, 0, 0, in.spec().nchannels, type, pixels);
  } catch (const std::exception& e) {
    throw BadInput(path + ": the image data is damaged (its reader failed: " + e.what() + ")");
  }
  // Decoders report damaged data (e.g. libjpeg's "premature end of data") as errors even when
  // they fill the rest of the image with grey, so any pending error fails the read.
  if (!ok || in.has_error()) {
    throw BadInput(path + ": the image data is damaged or truncated (" + Trimmed(in.geterror()) +
                   ")");
  }
  in.close();
}

}  // namespace benthic
