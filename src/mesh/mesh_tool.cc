// benthic-mesh as a tool: its --help summary and its record hooks for --status.
#include "benthic/core/project.h"
#include "benthic/mesh/mesh.h"

namespace benthic {

ToolInfo MeshToolInfo(const MeshOptions& options) {
  ToolInfo info{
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
  info.inputs_digest = [&options](const Project& p) { return MeshInputsDigest(p, options); };
  info.missing_output = [](const Project& p) { return FirstMissingFile(p, {"mesh/mesh.ply"}); };
  return info;
}

}  // namespace benthic
