// Fuzz target: COLMAP's sparse model readers, text and binary, with benthic's rig.txt, and the
// one-file readers of images.txt and points3D.txt. Input: one byte ('b' for the binary files,
// anything else text), then cameras, images, points3D and rig.txt joined by the separator.
#include <filesystem>
#include <string>

#include "benthic/model/colmap_model.h"
#include "harness.h"

namespace {

using benthic::fuzz::WriteInput;

std::string ModelDir(std::string_view bytes) {
  const std::string dir = benthic::fuzz::ScratchDir() + "/model";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const bool binary = !bytes.empty() && bytes[0] == 'b';
  if (!bytes.empty()) bytes.remove_prefix(1);
  const auto parts = benthic::fuzz::Split(bytes, 4);
  const char* ext = binary ? ".bin" : ".txt";
  WriteInput(parts[0], std::string("model/cameras") + ext);
  WriteInput(parts[1], std::string("model/images") + ext);
  WriteInput(parts[2], std::string("model/points3D") + ext);
  if (!parts[3].empty()) WriteInput(parts[3], "model/rig.txt");
  return dir;
}

void Model(std::string_view bytes) { benthic::ReadColmapModel(ModelDir(bytes)); }

void Images(std::string_view bytes) {
  const std::string dir = ModelDir(bytes);
  if (std::filesystem::exists(dir + "/images.txt")) {
    benthic::ReadColmapImagesText(dir + "/images.txt", benthic::ColmapPoints2D::kSkip);
    benthic::ReadColmapImagesText(dir + "/images.txt", benthic::ColmapPoints2D::kRead);
  }
}

void Points(std::string_view bytes) {
  const std::string dir = ModelDir(bytes);
  if (std::filesystem::exists(dir + "/points3D.txt"))
    benthic::ReadColmapPointsText(dir + "/points3D.txt");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  benthic::fuzz::Guard("colmap model", Model, bytes);
  benthic::fuzz::Guard("colmap images.txt", Images, bytes);
  benthic::fuzz::Guard("colmap points3D.txt", Points, bytes);
  return 0;
}
