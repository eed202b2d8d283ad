#include "benthic/texture/texture_output.h"

#include <filesystem>

#include "benthic/core/atomic_file.h"
#include "benthic/geometry/obj.h"
#include "benthic/image/image_io.h"

namespace fs = std::filesystem;

namespace benthic {

namespace {

// The mesh's geometry alone.
TriangleMesh GeometryOf(const TriangleMesh& mesh) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  out.normals = mesh.normals;
  out.faces = mesh.faces;
  return out;
}

}  // namespace

TriangleMesh TexturedMesh(const TriangleMesh& mesh, const Atlas& atlas) {
  TriangleMesh out = GeometryOf(mesh);
  out.uvs = atlas.uvs;
  out.face_materials = atlas.face_texture;
  for (std::size_t t = 0; t < atlas.textures.size(); ++t) {
    out.materials.push_back({"texture_" + std::to_string(t), "mesh_" + std::to_string(t) + ".png"});
  }
  // Faces no view saw: a grey material without a texture.
  const int untextured = static_cast<int>(out.materials.size());
  bool any = false;
  for (int& m : out.face_materials) {
    if (m < 0) {
      m = untextured;
      any = true;
    }
  }
  if (any) out.materials.push_back({"untextured", "", Eigen::Vector3f::Constant(0.5f)});
  return out;
}

TriangleMesh ColouredMesh(const TriangleMesh& mesh, const Atlas& atlas) {
  TriangleMesh out = GeometryOf(mesh);
  out.colours = atlas.vertex_colours;
  return out;
}

void WriteTextureOutput(const std::string& dir, const TriangleMesh& mesh, const Atlas& atlas,
                        const std::string& report_json) {
  const std::string staging = StagingFolderFor(dir);
  const fs::path s(staging);
  try {  // a failed write (a full disk) leaves the previous texture/ and no staging folder
    fs::create_directories(staging);
    for (std::size_t t = 0; t < atlas.textures.size(); ++t) {
      const Atlas::Texture& texture = atlas.textures[t];
      WriteImage8((s / ("mesh_" + std::to_string(t) + ".png")).string(), texture.rgb.data(),
                  texture.width, texture.height, 3);
    }
    WriteObj((s / "mesh.obj").string(), TexturedMesh(mesh, atlas));
    WriteMeshPly((s / "mesh-colours.ply").string(), ColouredMesh(mesh, atlas),
                 {"benthic-texture: vertex colours encoded like the images (value^(1/gamma))"});
    WriteFileAtomic((s / "report.json").string(), report_json);
    PutFolderInPlace(staging, dir);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(s, ec);
    throw;
  }
}

}  // namespace benthic
