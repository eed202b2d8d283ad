#pragma once
// A triangle mesh with optional per-vertex normals and colours and per-corner texture
// coordinates with materials, and its PLY files (ply.h; OBJ in obj.h). A mesh without faces
// is a point cloud as far as the readers go (benthic-eval measures both).
//
// PLY: the element `vertex` with `x y z` (written as float), optional `nx ny nz` (float) and
// `red green blue` (uchar; float 0..1 is read too), optional `confidence` (float: how well the
// samples support the vertex, as a mesher defines it); the element `face` with the list
// `vertex_indices` (`vertex_index` is read too; written as uchar-counted int) and, when the mesh
// has texture coordinates, the list `texcoord` (u v per corner, float: MeshLab's layout).
// Polygons are read as fans of triangles. Other elements and properties are ignored.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace benthic {

struct Material {
  std::string name;
  std::string diffuse_map;  // the texture image (OBJ's map_Kd), relative to the mesh file
  Eigen::Vector3f diffuse = Eigen::Vector3f::Ones();  // the colour (OBJ's Kd), 0..1
};

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // metres
  std::vector<Eigen::Vector3f> normals;   // per vertex, unit; empty when none
  std::vector<Eigen::Vector3f> colours;   // per vertex, 0..1 (an 8-bit value / 255); empty
  std::vector<float> confidences;          // per vertex; empty when none
  std::vector<Eigen::Vector3i> faces;     // triangles, indices into vertices; empty: a cloud
  // Texture coordinates per face corner (3 per face, in the face's order; u right, v up as OBJ
  // has them) and the material of each face (an index into materials). Empty when untextured.
  std::vector<Eigen::Vector2f> uvs;
  std::vector<int> face_materials;
  std::vector<Material> materials;

  bool IsMesh() const { return !faces.empty(); }
  bool HasNormals() const { return !normals.empty() && normals.size() == vertices.size(); }
  bool HasColour() const { return !colours.empty() && colours.size() == vertices.size(); }
  bool HasConfidences() const {
    return !confidences.empty() && confidences.size() == vertices.size();
  }
  bool HasUvs() const { return !uvs.empty() && uvs.size() == 3 * faces.size(); }
};

// BadInput naming `path` when a vertex has a non-finite coordinate or a face index is out of
// range; what every reader checks (an empty mesh passes: the caller decides if it may be).
void CheckTriangleMesh(const TriangleMesh& mesh, const std::string& path);

// Reads a PLY mesh or point cloud (then without faces). BadInput naming the file when it is not
// a PLY file, has no vertex x, y, z, a face list is missing or has fewer than 3 corners, or
// CheckTriangleMesh fails.
TriangleMesh ReadMeshPly(const std::string& path);

// Writes binary little-endian PLY, atomically, with the properties the mesh has. `comments` go
// into the header.
void WriteMeshPly(const std::string& path, const TriangleMesh& mesh,
                  const std::vector<std::string>& comments = {});

}  // namespace benthic
