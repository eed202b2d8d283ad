// Fuzz target: the Wavefront OBJ reader with its material file. Input: the OBJ, then (after the
// separator) input.mtl, which an OBJ names with `mtllib input.mtl`.
#include "benthic/geometry/obj.h"
#include "harness.h"

namespace {

void Read(std::string_view bytes) {
  const auto parts = benthic::fuzz::Split(bytes, 2);
  benthic::fuzz::WriteInput(parts[1], "input.mtl");
  benthic::ReadObj(benthic::fuzz::WriteInput(parts[0], "input.obj"));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  benthic::fuzz::Guard("obj", Read, std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
