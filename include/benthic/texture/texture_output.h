#pragma once
// The output of benthic-texture (step 9 of texture.h), in one folder:
//   mesh.obj           the mesh with a texture coordinate per face corner (geometry/obj.h)
//   mesh.mtl           one material per texture, its map_Kd the PNG, and a grey one without a
//                      texture ("untextured", Kd 0.5) for the faces no view saw
//   mesh_0.png ...     the textures, 8-bit RGB, encoded like the images (value^(1/gamma))
//   mesh-colours.ply   the same mesh with each vertex's colour (its corners' mean), no texture
//   report.json        format benthic-texture-report, version 1: the counts, the seam steps,
//                      the water model used or fitted, the effective options
// Written into a staging folder beside the output (core/atomic_file.h's StagingFolderFor) and
// put in place whole, so a killed run leaves the previous folder or the complete new one.
#include <string>

#include "benthic/geometry/triangle_mesh.h"
#include "benthic/texture/texture_atlas.h"

namespace benthic {

inline constexpr int kTextureReportVersion = 1;

// The textured mesh (uvs, materials) and the vertex-coloured one, from the mesh and its atlas.
TriangleMesh TexturedMesh(const TriangleMesh& mesh, const Atlas& atlas);
TriangleMesh ColouredMesh(const TriangleMesh& mesh, const Atlas& atlas);

// Writes every file into `dir` (replacing it whole). `report_json` is report.json's text.
void WriteTextureOutput(const std::string& dir, const TriangleMesh& mesh, const Atlas& atlas,
                        const std::string& report_json);

}  // namespace benthic
