// benthic-texture as a tool: its --help summary and its record hooks for --status.
#include "benthic/core/project.h"
#include "benthic/texture/texture.h"

namespace benthic {

ToolInfo TextureToolInfo(const TextureOptions& options) {
  ToolInfo info{
      "benthic-texture", "texture",
      "Textures a mesh (mesh/mesh.ply, or --mesh FILE: PLY or OBJ) from a project's sparse "
      "model (sparse/: its cameras and poses) and images: each face's views by ray casting, "
      "outlier views dropped, one view per face by a Markov random field (alpha-expansion), "
      "the patches' colours levelled across seams, optionally the water column undone per "
      "texel from its range (--water model|estimate), and the patches packed into texture "
      "atlases. Writes <project>/texture/: mesh.obj + mesh.mtl + mesh_N.png, mesh-colours.ply "
      "(vertex colours) and report.json, replaced whole once complete.\n"
      "  benthic-texture --project P [--mesh FILE] [--water none|model|estimate]"};
  info.inputs_digest = [&options](const Project& p) { return TextureInputsDigest(p, options); };
  info.missing_output = [](const Project& p) { return FirstMissingFile(p, TextureOutputFiles()); };
  return info;
}

}  // namespace benthic
