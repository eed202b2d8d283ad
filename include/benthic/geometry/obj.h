#pragma once
// Wavefront OBJ meshes with their MTL materials: what benthic-texture writes and what any
// mesh tool reads.
//
// Read (a '#' starts a comment; Windows line ends are fine): `v x y z [r g b]` (colours kept
// only when every vertex has them), `vt u [v]`,
// `f a b c ...` with corners `v`, `v/vt`, `v//vn` or `v/vt/vn` (1-based, or negative counting
// back; polygons become fans of triangles), `mtllib FILE` (read relative to the OBJ: `newmtl
// NAME`, `Kd R G B` and `map_Kd IMAGE`) and `usemtl NAME`. Normals, groups and everything else are
// ignored. Texture coordinates are kept only when every face has them.
//
// Written: a header comment, `mtllib` when the mesh has materials, `v x y z` (17 significant
// digits), `vn` per vertex when the mesh has normals, `vt` per face corner, then `usemtl` and
// `f v/vt/vn` runs. The MTL file beside it (same stem, .mtl) gets one `newmtl` per material with
// its diffuse colour (Kd) and, when it has one, its `map_Kd`. Both files are written atomically.
#include <string>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

// BadInput naming the file and line for a malformed vertex or face, or a face index that refers
// to no vertex read so far; then CheckTriangleMesh. What only loses the texture is no error: a
// texture coordinate index that refers to nothing leaves the mesh untextured, and a material
// file that cannot be read is a warning (the materials have no textures).
TriangleMesh ReadObj(const std::string& path);

// Writes `path` (and its .mtl when mesh.materials is not empty). InternalError when the mesh's
// optional parts do not match its size.
void WriteObj(const std::string& path, const TriangleMesh& mesh);

}  // namespace benthic
