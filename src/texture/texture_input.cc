#include "benthic/texture/texture_input.h"

#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/geometry/obj.h"

namespace fs = std::filesystem;

namespace benthic {

TriangleMesh ReadTextureMesh(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw BadInput(path + ": the mesh is missing (run benthic-mesh, or give one with --mesh)");
  }
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  TriangleMesh mesh = ext == ".obj" ? ReadObj(path) : ReadMeshPly(path);
  if (mesh.faces.empty()) {
    throw BadInput(path + ": the mesh has no faces (" + std::to_string(mesh.vertices.size()) +
                   " vertices): texturing needs a triangle mesh, not a point cloud");
  }
  // Only the geometry is textured: the input's own colours and texture are not kept.
  mesh.colours.clear();
  mesh.uvs.clear();
  mesh.face_materials.clear();
  mesh.materials.clear();
  mesh.confidences.clear();
  return mesh;
}

TextureInput ReadTextureInput(const Project& project, const std::string& mesh_path,
                              ViewImages images) {
  TextureInput input;
  input.mesh_path = mesh_path;
  input.mesh = ReadTextureMesh(mesh_path);
  input.model = ReadDenseInput(project, images);
  return input;
}

RgbImage LoadViewImage(const DenseView& view) { return ReadViewImage(view); }

}  // namespace benthic
