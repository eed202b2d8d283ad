// Fuzz target: the calibration readers (OpenCV's YAML or XML formats, stereo and mono).
// Input: one byte of settings, then one or two files joined by the separator (OpenCV's sample
// writes intrinsics.yml and extrinsics.yml). The byte: bit 0 XML (else YAML), bit 1 a second
// file, bit 2 an image size to fall back on (benthic-init gives the first image's), bit 3 T in
// millimetres (else metres).
#include <optional>
#include <string>
#include <vector>

#include "benthic/camera/calibration.h"
#include "harness.h"

namespace {

struct Input {
  std::vector<std::string> files;
  std::optional<benthic::ImageSizeFallback> size;
  std::string unit;
};

Input Prepare(std::string_view bytes) {
  const unsigned char settings = bytes.empty() ? 0 : static_cast<unsigned char>(bytes[0]);
  if (!bytes.empty()) bytes.remove_prefix(1);
  const std::string ext = (settings & 1) ? ".xml" : ".yml";
  Input input;
  const auto parts = benthic::fuzz::Split(bytes, 2);
  input.files.push_back(benthic::fuzz::WriteInput(parts[0], "intrinsics" + ext));
  if (settings & 2) input.files.push_back(benthic::fuzz::WriteInput(parts[1], "extrinsics" + ext));
  if (settings & 4) input.size = benthic::ImageSizeFallback{640, 480, "left/0000.png"};
  input.unit = (settings & 8) ? "mm" : "m";
  return input;
}

void Stereo(std::string_view bytes) {
  const Input input = Prepare(bytes);
  benthic::ReadStereoCalibration(input.files, input.unit, input.size);
}

void Mono(std::string_view bytes) {
  const Input input = Prepare(bytes);
  benthic::ReadCameraCalibration(input.files, input.size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  benthic::fuzz::Guard("stereo calibration", Stereo, bytes);
  benthic::fuzz::Guard("camera calibration", Mono, bytes);
  return 0;
}
