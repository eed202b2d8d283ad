#pragma once
// A model or ground truth as benthic-eval sees it: a triangle mesh (a point cloud has no
// faces; geometry/triangle_mesh.h) and the file it was read from, for messages. Read from PLY
// (geometry/triangle_mesh.h), OBJ (geometry/obj.h) or a COLMAP text sparse model's
// points3D.txt (`ID X Y Z R G B ERROR TRACK...` per line, `#` comments). A textured OBJ
// (benthic-texture's) comes with its materials' images, decoded to RGB in [0, 1].
#include <Eigen/Geometry>
#include <string>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct TextureImage {
  int width = 0, height = 0;  // 0 x 0: the material has no texture (its faces have no colour)
  std::vector<float> rgb;     // rows top to bottom
};

struct Model : TriangleMesh {
  std::string path;  // where it was read from (for messages)
  std::vector<TextureImage> textures;  // per material, when the model is textured

  // True when every face has texture coordinates and a material, and the materials' images are
  // loaded (a material without one, such as benthic-texture's "untextured", colours nothing).
  bool HasTexture() const {
    return HasUvs() && !textures.empty() && textures.size() == materials.size() &&
           face_materials.size() == faces.size();
  }
};

// The texture's colour at OBJ texture coordinates (u right, v up from the bottom row),
// bilinear, clamped at the edges; NaN for a material without a texture.
Eigen::Vector3f TextureColour(const TextureImage& texture, const Eigen::Vector2f& uv);

// Reads by content and name: "ply" magic, ".obj", "points3D.txt". Throws BadInput naming the
// file for anything else, a malformed file, no vertices, a non-finite coordinate or a face
// index out of range. An OBJ's texture images are read from beside it (map_Kd, relative to the
// OBJ); one that is missing or unreadable loses the texture with a warning (the geometry is
// still measured), as a lost material file does. The faces of a material without map_Kd have no
// colour: their samples are left out of the photometric figures.
Model ReadModel(const std::string& path);

Model ReadColmapPoints(const std::string& path);

// Throws BadInput naming the file when `model` is not a mesh, or when its triangles do not form
// a manifold, consistently oriented surface (CGAL's is_polygon_soup_a_polygon_mesh): what a
// ground truth must be.
void CheckManifoldMesh(const Model& model);

}  // namespace benthic
