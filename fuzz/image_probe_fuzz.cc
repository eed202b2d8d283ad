// Fuzz target: the image-header probe (OpenImageIO), and for an image small enough the full
// decode and benthic's readers. Input: one byte choosing the file's extension (which OpenImageIO
// tries first), then the file.
#include <array>
#include <string>

#include "benthic/image/image.h"
#include "benthic/image/image_probe.h"
#include "harness.h"

namespace {

constexpr std::array<const char*, 7> kExtensions = {".png", ".jpg", ".tif", ".pgm",
                                                    ".ppm", ".bmp", ".exr"};
// Decoding is tried up to this many pixels (256 x 256), so that an input runs in milliseconds:
// a damaged 1-megapixel EXR took 20 s to decode three times under the sanitizers.
constexpr long long kMaxDecodedPixels = 1 << 16;

std::string Prepare(std::string_view bytes) {
  const unsigned char which = bytes.empty() ? 0 : static_cast<unsigned char>(bytes[0]);
  if (!bytes.empty()) bytes.remove_prefix(1);
  return benthic::fuzz::WriteInput(bytes,
                                   std::string("input") + kExtensions[which % kExtensions.size()]);
}

void Read(std::string_view bytes) {
  const std::string path = Prepare(bytes);
  const benthic::ImageInfo info = benthic::ProbeImage(path, benthic::VerifyLevel::kHeader);
  if (static_cast<long long>(info.width) * info.height > kMaxDecodedPixels) return;
  benthic::ProbeImage(path, benthic::VerifyLevel::kFull);
  const benthic::ExpectedSize expected{info.width, info.height};
  benthic::ReadImage(path, &expected);
  benthic::ReadGrey8(path);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  benthic::fuzz::Guard("image", Read, std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
