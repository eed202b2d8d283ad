#pragma once
// The atlas (step 8 of texture.h): each patch's chart is the part of its view's image that the
// patch covers, one texel per image pixel, so a texel is a pixel of the original image (no
// resampling): the chart's texel (i, j) is the image's pixel (x0 + i, y0 + j), where (x0, y0)
// is the chart's corner (the patch's bounding box in the image, widened by `padding` texels).
//
// Each texel whose centre lies in one of the patch's projected triangles gets that pixel's
// colour, made into the output colour (TexelColouring): linearised (value^gamma), restored
// through the water model at the surface point the texel shows (water_compensation.h),
// re-encoded (^(1/gamma)), plus the colour correction of levelling.h interpolated from the
// triangle's patch vertices. Texels of the padding get the mean of their filled neighbours,
// ring by ring, so that a renderer's bilinear and mipmapped lookups near a chart's edge do not
// bleed in the neighbouring chart. Faces without a view have no texture (texture -1, uv 0 0).
//
// Texture coordinates (OBJ's: u right, v up from the bottom row) place each corner where its
// vertex projects in the chart: u = (X + x - x0) / W, v = 1 - (Y + y - y0) / H, with (x, y)
// the projection (COLMAP convention: a pixel centre is at +0.5), (X, Y) the chart's place in
// the atlas and W x H the atlas's size.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "benthic/core/progress.h"
#include "benthic/texture/face_graph.h"
#include "benthic/texture/lights.h"
#include "benthic/texture/patches.h"
#include "benthic/texture/texture_input.h"
#include "benthic/texture/water_compensation.h"

namespace benthic {

struct TexelColouring {
  double gamma = 2.2;
  const WaterCompensation* water = nullptr;               // nullptr: none
  const std::vector<Falloff>* falloff = nullptr;          // per view (nullptr: F = 1)
  const std::vector<ViewLights>* lights = nullptr;        // per view (nullptr: at the camera)
  const std::vector<Eigen::Vector3f>* offsets = nullptr;  // per patch vertex, encoded units

  // The output colour (encoded, [0, 1]) of image value `stored` (encoded), seen by a view at
  // `pixel` of a surface point with `texel` geometry, whose patch-vertex correction is `offset`.
  Eigen::Vector3f Colour(const Eigen::Vector3f& stored, const TexelGeometry& texel,
                         const Eigen::Vector3f& offset) const;
  // What view `view` (seen from `frame`) sees at `point` on `face`.
  TexelGeometry Geometry(int view, const struct ViewFrame& frame, const FaceGeometry& geometry,
                         int face, const Eigen::Vector3d& point) const;
};

struct AtlasOptions {
  int max_size = 8192;
  int padding = 4;
};

struct Atlas {
  struct Texture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // rows top to bottom
  };
  std::vector<Texture> textures;
  std::vector<Eigen::Vector2f> uvs;   // per face corner
  std::vector<int> face_texture;      // per face: its texture, -1 for a face without a view
  std::vector<Eigen::Vector3f> vertex_colours;  // per mesh vertex: its textured corners' mean,
                                                // encoded; grey (0.5) with none
};

// The surface geometry of a point `point` on face `face` seen from `frame` (range, lights,
// angle), for TexelColouring and the water fit; `lights` nullptr: a light at the camera.
TexelGeometry TexelGeometryOf(const struct ViewFrame& frame, const FaceGeometry& geometry,
                              int face, const Eigen::Vector3d& point, const Falloff* falloff,
                              const ViewLights* lights);

// The output colour, with correction `offset`, of the surface point `point` of `face` as view
// `view` (from `frame`) sees it in `image` (bilinear at its projection).
Eigen::Vector3f SeenColour(int view, const struct ViewFrame& frame, const RgbImage& image,
                           const FaceGeometry& geometry, int face, const Eigen::Vector3d& point,
                           const TexelColouring& colouring,
                           const Eigen::Vector3f& offset = Eigen::Vector3f::Zero());

// Where each patch vertex projects in its patch's view (COLMAP convention).
std::vector<Eigen::Vector2d> ProjectPatchVertices(const TriangleMesh& mesh,
                                                  const std::vector<DenseView>& views,
                                                  const Patches& patches);

// BadInput naming --max-texture-size when a chart does not fit.
Atlas BuildAtlas(const TriangleMesh& mesh, const FaceGeometry& geometry,
                 const std::vector<DenseView>& views, const Patches& patches,
                 const ViewImageLoader& load, const TexelColouring& colouring,
                 const AtlasOptions& options, ProgressSink& progress);

}  // namespace benthic
