#pragma once
// What benthic-texture works on: the mesh and the model's views (mvs/workspace.h's DenseView:
// the camera with its distortion, the pose, the image file).
#include <functional>
#include <string>

#include "benthic/core/project.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mvs/dense_image.h"
#include "benthic/mvs/workspace.h"

namespace benthic {

struct TextureInput {
  std::string mesh_path;
  TriangleMesh mesh;
  DenseInput model;  // <project>/sparse/ and the images of its views
};

// A mesh by its name: .obj through geometry/obj.h, anything else as PLY. BadInput naming the
// file when it is unreadable, malformed or has no faces.
TriangleMesh ReadTextureMesh(const std::string& path);

// The mesh and the project's model. BadInput naming what is wrong (ReadTextureMesh's, and
// ReadDenseInput's: no sparse model, images missing or of another size than their cameras).
TextureInput ReadTextureInput(const Project& project, const std::string& mesh_path,
                              ViewImages images);

// How a step gets a view's image: RGB as stored (not linearised), [0, 1].
using ViewImageLoader = std::function<RgbImage(const DenseView& view)>;
// ReadViewImage (mvs/dense_image.h): the view's file.
RgbImage LoadViewImage(const DenseView& view);

}  // namespace benthic
