// Fuzz target: the PLY codec (ReadPlyHeader, ReadPly), the point cloud and mesh readers over it
// and COLMAP's visibility file. Input: the PLY file, then (after the separator) a fused.ply.vis.
// A file ReadPly accepts must also survive a write and a second read with the same elements.
#include <cstdio>
#include <cstdlib>

#include "benthic/geometry/ply.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "harness.h"

namespace {

using benthic::fuzz::Split;
using benthic::fuzz::WriteInput;

void Header(std::string_view bytes) {
  benthic::ReadPlyHeader(WriteInput(Split(bytes, 2)[0], "input.ply"));
}

void RoundTrip(std::string_view bytes) {
  const benthic::PlyData data = benthic::ReadPly(WriteInput(Split(bytes, 2)[0], "input.ply"));
  const std::string copy = benthic::fuzz::ScratchDir() + "/copy.ply";
  benthic::WritePly(copy, data);
  const benthic::PlyData again = benthic::ReadPly(copy);
  bool same = again.elements.size() == data.elements.size();
  for (std::size_t e = 0; same && e < data.elements.size(); ++e)
    same = again.elements[e].count == data.elements[e].count &&
           again.elements[e].properties.size() == data.elements[e].properties.size();
  if (!same) {
    std::fprintf(stderr, "fuzz ply: the file written from a read one reads back otherwise\n");
    std::abort();
  }
}

void Cloud(std::string_view bytes) {
  const auto parts = Split(bytes, 2);
  benthic::PointCloud cloud = benthic::ReadPointCloud(WriteInput(parts[0], "input.ply"));
  if (!parts[1].empty()) benthic::ReadVisibility(WriteInput(parts[1], "input.ply.vis"), cloud);
}

void Mesh(std::string_view bytes) {
  benthic::ReadMeshPly(WriteInput(Split(bytes, 2)[0], "input.ply"));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  benthic::fuzz::Guard("ply header", Header, bytes);
  benthic::fuzz::Guard("ply round trip", RoundTrip, bytes);
  benthic::fuzz::Guard("ply point cloud", Cloud, bytes);
  benthic::fuzz::Guard("ply mesh", Mesh, bytes);
  return 0;
}
