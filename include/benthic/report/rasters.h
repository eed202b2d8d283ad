#pragma once
// The report's pictures (PNG, through the image module): the coverage map (points seen from
// above, coloured by the number of views), the mesh view (ray cast through geometry's
// RayCaster), and thumbnails of the survey's images.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "benthic/geometry/triangle_mesh.h"
#include "benthic/report/top_view.h"

namespace benthic {

class Image;

// 8-bit RGB, rows top to bottom.
struct RgbRaster {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* At(int x, int y) const {
    return &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
  }
};
// Written atomically through the image module (WriteImage8); the format follows the extension.
void WriteRaster(const std::string& path, const RgbRaster& raster);

// --- Coverage ---

// The colour of a number of views: 1, 2, ..., 9 and "10 or more" each a colour of a ramp from
// dark red (1) through orange and yellow to green and blue (10+); 0 is grey.
Eigen::Vector3f ViewsColour(int views);
inline constexpr int kViewsColours = 10;

// The points seen through `view`, fitted into `long_side` pixels (FitScreen, margin 8), on a
// white background: every k-th point (k = ceil(n / max_points), so at most max_points),
// each drawn as one pixel (a 3 x 3 square when fewer than 20 000 are drawn), a pixel holding
// several points taking the most views among them. `views` has one entry per point.
RgbRaster CoverageRaster(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& views,
                         const TopView& view, int long_side, std::size_t max_points);

// --- The mesh view ---

// The mesh seen through `view`, orthographic, fitted into `long_side` pixels (FitScreen over the
// vertices, margin 8): one ray along view.forward through each pixel's centre from in front of
// the mesh, its closest hit coloured by the hit triangle's vertex colours (barycentric), or by
// its depth when the mesh has none (a ramp from sand, nearest, to dark blue, furthest), and
// shaded by the triangle's normal: 0.35 + 0.65 |n . l| with the light from the viewer's upper
// left, l = unit(-forward - 0.5 right - 0.5 down). Background (no hit) light grey (235).
// InternalError when the mesh has no faces.
RgbRaster RenderMeshView(const TriangleMesh& mesh, const TopView& view, int long_side);

// --- Thumbnails ---

// The image reduced to `width` pixels (height in proportion, at least 1) by averaging each
// output pixel's footprint of source pixels (a box filter, weights by overlap); grey images
// become RGB, a fourth channel is dropped. Samples in 0..1 map to 0..255.
RgbRaster Thumbnail(const Image& image, int width);

}  // namespace benthic
