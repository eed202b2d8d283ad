// benthic-mesh: a triangle mesh of the surface from an oriented point cloud.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/mesh/mesh.h"

int main(int argc, char** argv) {
  benthic::MeshOptions options;
  const benthic::ToolInfo info{
      "benthic-mesh", "mesh",
      "Meshes an oriented point cloud (benthic-mvs's <project>/dense/fused.ply, or any PLY cloud "
      "with normals given by --points; lengths in metres) into <project>/mesh/mesh.ply: binary "
      "PLY in metres with per-vertex normals, colours (from the nearest points) and a "
      "confidence. poisson: screened Poisson (Open3D, Kazhdan's code), then trimmed to where "
      "there were points, by density and by distance; fssr: floating-scale surface "
      "reconstruction, open, using each point's scale (a cloud without a 'scale' property gets "
      "one from its neighbour spacing). Both are then cleaned: non-manifold faces and vertices, "
      "needle and degenerate faces, small pieces, and decimated with --faces N. A rerun with the "
      "same options and cloud keeps the mesh; --force redoes it.\n"
      "  benthic-mesh --project P [--method poisson|fssr] [--points FILE] [--faces N]"};
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::MeshSummary s = benthic::RunMesh(options, context);
    if (s.up_to_date) {
      spdlog::info("mesh: {} is up to date (same options and cloud); --force redoes it", s.output);
      return;
    }
    spdlog::info("mesh: {}", s.message);
    spdlog::info("mesh: wrote {}", s.output);
  });
}
