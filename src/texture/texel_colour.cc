// The colour of one texel (texture_atlas.h's TexelColouring) and the geometry it needs.
#include <algorithm>
#include <cmath>

#include "benthic/image/sampling.h"
#include "benthic/texture/observations.h"
#include "benthic/texture/texture_atlas.h"

namespace benthic {

Eigen::Vector3f TexelColouring::Colour(const Eigen::Vector3f& stored, const TexelGeometry& texel,
                                       const Eigen::Vector3f& offset) const {
  Eigen::Vector3f out = stored;
  if (water && water->mode != "none") {
    Eigen::Vector3f linear;
    for (int c = 0; c < 3; ++c) linear[c] = std::pow(std::max(stored[c], 0.0f), static_cast<float>(gamma));
    const Eigen::Vector3f restored = water->Restore(linear, texel);
    for (int c = 0; c < 3; ++c) {
      out[c] = std::pow(std::max(restored[c], 0.0f), static_cast<float>(1 / gamma));
    }
  }
  return (out + offset).cwiseMax(0.0f).cwiseMin(1.0f);
}

TexelGeometry TexelGeometryOf(const ViewFrame& frame, const FaceGeometry& geometry, int face,
                              const Eigen::Vector3d& point, const Falloff* falloff,
                              const ViewLights* lights) {
  TexelGeometry t;
  t.falloff = falloff;
  t.range = (frame.centre - point).norm();
  static const ViewLights kAtTheCamera;
  t.lights = LightPathsAt(lights ? *lights : kAtTheCamera, frame.centre, point, geometry.normals[face]);
  const Eigen::Vector3d in_camera = frame.InCamera(point);
  t.cos_axis = in_camera.z() / in_camera.norm();
  t.pixel = ImageFromCamera(frame.field.camera(), in_camera);
  return t;
}

TexelGeometry TexelColouring::Geometry(int view, const ViewFrame& frame,
                                       const FaceGeometry& geometry, int face,
                                       const Eigen::Vector3d& point) const {
  return TexelGeometryOf(frame, geometry, face, point, falloff ? &(*falloff)[view] : nullptr,
                         lights ? &(*lights)[view] : nullptr);
}

Eigen::Vector3f SeenColour(int view, const ViewFrame& frame, const RgbImage& image,
                           const FaceGeometry& geometry, int face, const Eigen::Vector3d& point,
                           const TexelColouring& colouring, const Eigen::Vector3f& offset) {
  const TexelGeometry g = colouring.Geometry(view, frame, geometry, face, point);
  const PixelGrid<float> grid{image.pixels.data(), image.width, image.height, 3};
  const Eigen::Vector3f stored(static_cast<float>(SampleClamped(grid, g.pixel, 0)),
                               static_cast<float>(SampleClamped(grid, g.pixel, 1)),
                               static_cast<float>(SampleClamped(grid, g.pixel, 2)));
  return colouring.Colour(stored, g, offset);
}

}  // namespace benthic
