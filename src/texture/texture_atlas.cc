// Step 8 of texture.h: charts cut from the views' images and packed into textures
// (texture_atlas.h).
#include "benthic/texture/texture_atlas.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "benthic/image/sampling.h"
#include "benthic/texture/atlas_packing.h"
#include "benthic/texture/observations.h"

namespace benthic {
namespace {

constexpr float kGrey = 0.5f;
constexpr double kInsideTolerance = 1e-7;

struct Chart {
  Eigen::Vector2i origin{0, 0};  // the image pixel of texel (0, 0)
  Eigen::Vector2i size{0, 0};
};

// A texture being filled: RGB and which texels are set.
struct Canvas {
  int width = 0, height = 0;
  std::vector<float> rgb;
  std::vector<std::uint8_t> set;
  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

std::vector<Chart> ChartsOf(const Patches& patches, const std::vector<Eigen::Vector2d>& pixels,
                            int padding) {
  std::vector<Eigen::Vector2d> low(patches.patches.size(), Eigen::Vector2d::Constant(1e300));
  std::vector<Eigen::Vector2d> high(patches.patches.size(), Eigen::Vector2d::Constant(-1e300));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const int p = patches.vertices[i].patch;
    low[p] = low[p].cwiseMin(pixels[i]);
    high[p] = high[p].cwiseMax(pixels[i]);
  }
  std::vector<Chart> charts(patches.patches.size());
  for (std::size_t p = 0; p < charts.size(); ++p) {
    const Eigen::Vector2i a(static_cast<int>(std::floor(low[p].x())) - padding,
                            static_cast<int>(std::floor(low[p].y())) - padding);
    const Eigen::Vector2i b(static_cast<int>(std::ceil(high[p].x())) + padding,
                            static_cast<int>(std::ceil(high[p].y())) + padding);
    charts[p] = {a, b - a};
  }
  return charts;
}

// The texels of face `f` of a patch whose chart sits at `place` in `canvas`; `corner_colour`
// gets the face's three corners' colours.
struct ChartFiller {
  const TriangleMesh& mesh;
  const FaceGeometry& geometry;
  const Patches& patches;
  const std::vector<Eigen::Vector2d>& pixels;
  const TexelColouring& colouring;
  const ViewFrame& frame;
  int view;
  const RgbImage& image;

  Eigen::Vector3f Stored(int x, int y) const {
    x = std::clamp(x, 0, image.width - 1);
    y = std::clamp(y, 0, image.height - 1);
    const float* p = &image.pixels[3 * (static_cast<std::size_t>(y) * image.width + x)];
    return {p[0], p[1], p[2]};
  }

  Eigen::Vector3f Offset(int f, const Eigen::Vector3d& w) const {
    if (!colouring.offsets) return Eigen::Vector3f::Zero();
    Eigen::Vector3f o = Eigen::Vector3f::Zero();
    for (int k = 0; k < 3; ++k) {
      o += static_cast<float>(w[k]) * (*colouring.offsets)[patches.corners[3 * static_cast<std::size_t>(f) + k]];
    }
    return o;
  }

  Eigen::Vector3f At(int f, const Eigen::Vector3d& w, const Eigen::Vector2d& pixel,
                     const Eigen::Vector3f& stored) const {
    const Eigen::Vector3i& t = mesh.faces[f];
    const Eigen::Vector3d point =
        w[0] * mesh.vertices[t[0]] + w[1] * mesh.vertices[t[1]] + w[2] * mesh.vertices[t[2]];
    TexelGeometry g = colouring.Geometry(view, frame, geometry, f, point);
    g.pixel = pixel;
    return colouring.Colour(stored, g, Offset(f, w));
  }

  void Fill(int f, const Chart& chart, const Eigen::Vector2i& place, Canvas& canvas,
            Eigen::Vector3f* corner_colour) const {
    std::array<Eigen::Vector2d, 3> q;  // corners in chart texels
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d& px = pixels[patches.corners[3 * static_cast<std::size_t>(f) + k]];
      q[k] = px - chart.origin.cast<double>();
      corner_colour[k] = SeenColour(view, frame, image, geometry, f, mesh.vertices[mesh.faces[f][k]],
                                    colouring, Offset(f, Eigen::Vector3d::Unit(k)));
    }
    const double area = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
    if (std::abs(area) < 1e-12) return;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].x(), q[1].x(), q[2].x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({q[0].y(), q[1].y(), q[2].y()}))));
    const int x1 = std::min(chart.size.x() - 1, static_cast<int>(std::ceil(std::max({q[0].x(), q[1].x(), q[2].x()}))));
    const int y1 = std::min(chart.size.y() - 1, static_cast<int>(std::ceil(std::max({q[0].y(), q[1].y(), q[2].y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d c(x + 0.5, y + 0.5);
        const auto edge = [&](int i, int j) {
          return ((q[j] - q[i]).x() * (c - q[i]).y() - (q[j] - q[i]).y() * (c - q[i]).x()) / area;
        };
        const Eigen::Vector3d w(edge(1, 2), edge(2, 0), edge(0, 1));
        if (w.minCoeff() < -kInsideTolerance) continue;
        const Eigen::Vector2i image_px = chart.origin + Eigen::Vector2i(x, y);
        const Eigen::Vector3f colour =
            At(f, w, c + chart.origin.cast<double>(), Stored(image_px.x(), image_px.y()));
        const std::size_t i = canvas.Index(place.x() + x, place.y() + y);
        for (int ch = 0; ch < 3; ++ch) canvas.rgb[3 * i + ch] = colour[ch];
        canvas.set[i] = 1;
      }
    }
  }
};

// Fills the unset texels of a rectangle with their set neighbours' mean, ring by ring.
void Dilate(Canvas& canvas, const Eigen::Vector2i& place, const Eigen::Vector2i& size, int rings) {
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<std::pair<std::size_t, Eigen::Vector3f>> fills;
    for (int y = place.y(); y < place.y() + size.y(); ++y) {
      for (int x = place.x(); x < place.x() + size.x(); ++x) {
        if (canvas.set[canvas.Index(x, y)]) continue;
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < place.x() || yy < place.y() || xx >= place.x() + size.x() ||
                yy >= place.y() + size.y()) {
              continue;
            }
            const std::size_t j = canvas.Index(xx, yy);
            if (canvas.set[j] != 1) continue;
            sum += Eigen::Vector3f(canvas.rgb[3 * j], canvas.rgb[3 * j + 1], canvas.rgb[3 * j + 2]);
            ++n;
          }
        }
        if (n > 0) fills.push_back({canvas.Index(x, y), sum / static_cast<float>(n)});
      }
    }
    for (const auto& [i, colour] : fills) {
      for (int ch = 0; ch < 3; ++ch) canvas.rgb[3 * i + ch] = colour[ch];
      canvas.set[i] = 2;  // counts as set from the next ring on
    }
    for (int y = place.y(); y < place.y() + size.y(); ++y) {
      for (int x = place.x(); x < place.x() + size.x(); ++x) {
        std::uint8_t& s = canvas.set[canvas.Index(x, y)];
        if (s == 2) s = 1;
      }
    }
  }
}

}  // namespace

std::vector<Eigen::Vector2d> ProjectPatchVertices(const TriangleMesh& mesh,
                                                  const std::vector<DenseView>& views,
                                                  const Patches& patches) {
  std::vector<Eigen::Vector2d> pixels(patches.vertices.size());
  std::map<int, ViewFrame> frames;
  for (const Patch& p : patches.patches) frames.try_emplace(p.view, views[p.view]);
  tbb::parallel_for(std::size_t{0}, pixels.size(), [&](std::size_t i) {
    const PatchVertex& pv = patches.vertices[i];
    const ViewFrame& frame = frames.at(patches.patches[pv.patch].view);
    pixels[i] = ImageFromCamera(frame.field.camera(), frame.InCamera(mesh.vertices[pv.vertex]));
  });
  return pixels;
}

namespace {

// Each face's corners' texture coordinates; (0, 0) for a face without a patch.
void TextureCoordinates(const Patches& patches, const std::vector<Eigen::Vector2d>& pixels,
                        const std::vector<Chart>& charts, const Packing& packing, Atlas& atlas) {
  const std::size_t faces = patches.face_patch.size();
  atlas.uvs.assign(3 * faces, Eigen::Vector2f::Zero());
  atlas.face_texture.assign(faces, -1);
  for (std::size_t f = 0; f < faces; ++f) {
    const int p = patches.face_patch[f];
    if (p < 0) continue;
    const PlacedRect& place = packing.rects[p];
    const Eigen::Vector2i& size = packing.atlases[place.atlas];
    atlas.face_texture[f] = place.atlas;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d at = place.origin.cast<double>() + pixels[patches.corners[3 * f + k]] -
                                 charts[p].origin.cast<double>();
      atlas.uvs[3 * f + k] = Eigen::Vector2f(static_cast<float>(at.x() / size.x()),
                                             static_cast<float>(1 - at.y() / size.y()));
    }
  }
}

// Each vertex's colour: the mean of its textured corners', grey without one.
std::vector<Eigen::Vector3f> VertexColours(const TriangleMesh& mesh, const Patches& patches,
                                           const std::vector<Eigen::Vector3f>& corner_colours) {
  std::vector<Eigen::Vector3f> sum(mesh.vertices.size(), Eigen::Vector3f::Zero());
  std::vector<int> count(mesh.vertices.size(), 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (patches.face_patch[f] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      sum[mesh.faces[f][k]] += corner_colours[3 * f + k];
      ++count[mesh.faces[f][k]];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v) {
    sum[v] = count[v] ? Eigen::Vector3f(sum[v] / static_cast<float>(count[v]))
                      : Eigen::Vector3f::Constant(kGrey);
  }
  return sum;
}

Atlas::Texture Quantised(const Canvas& c) {
  Atlas::Texture t{c.width, c.height, std::vector<std::uint8_t>(c.rgb.size())};
  for (std::size_t i = 0; i < c.rgb.size(); ++i) {
    t.rgb[i] = static_cast<std::uint8_t>(std::lround(std::clamp(c.rgb[i], 0.0f, 1.0f) * 255));
  }
  return t;
}

}  // namespace

Atlas BuildAtlas(const TriangleMesh& mesh, const FaceGeometry& geometry,
                 const std::vector<DenseView>& views, const Patches& patches,
                 const ViewImageLoader& load, const TexelColouring& colouring,
                 const AtlasOptions& options, ProgressSink& progress) {
  const std::vector<Eigen::Vector2d> pixels = ProjectPatchVertices(mesh, views, patches);
  const std::vector<Chart> charts = ChartsOf(patches, pixels, options.padding);
  std::vector<Eigen::Vector2i> sizes;
  for (const Chart& c : charts) sizes.push_back(c.size);
  const Packing packing = PackRectangles(sizes, options.max_size,
                                         "--max-texture-size " + std::to_string(options.max_size));
  std::vector<Canvas> canvases(packing.atlases.size());
  for (std::size_t a = 0; a < canvases.size(); ++a) {
    Canvas& c = canvases[a];
    c.width = packing.atlases[a].x();
    c.height = packing.atlases[a].y();
    c.rgb.assign(3 * static_cast<std::size_t>(c.width) * c.height, kGrey);
    c.set.assign(static_cast<std::size_t>(c.width) * c.height, 0);
  }
  std::map<int, std::vector<int>> patches_of_view;
  for (std::size_t p = 0; p < patches.patches.size(); ++p) {
    patches_of_view[patches.patches[p].view].push_back(static_cast<int>(p));
  }
  std::vector<std::pair<int, std::vector<int>>> work(patches_of_view.begin(), patches_of_view.end());
  std::vector<Eigen::Vector3f> corner_colours(3 * mesh.faces.size(), Eigen::Vector3f::Constant(kGrey));
  Progress report(progress, "texture", "atlas", work.size());
  tbb::parallel_for(std::size_t{0}, work.size(), [&](std::size_t k) {
    const int v = work[k].first;
    const ViewFrame frame(views[v]);
    const RgbImage image = load(views[v]);
    const ChartFiller filler{mesh, geometry, patches, pixels, colouring, frame, v, image};
    for (int p : work[k].second) {
      const PlacedRect& place = packing.rects[p];
      Canvas& canvas = canvases[place.atlas];
      for (int f : patches.patches[p].faces) {
        filler.Fill(f, charts[p], place.origin, canvas, &corner_colours[3 * static_cast<std::size_t>(f)]);
      }
      Dilate(canvas, place.origin, charts[p].size, options.padding + 1);
    }
    report.Advance();
  });
  report.Finish();
  Atlas atlas;
  TextureCoordinates(patches, pixels, charts, packing, atlas);
  atlas.vertex_colours = VertexColours(mesh, patches, corner_colours);
  for (const Canvas& c : canvases) atlas.textures.push_back(Quantised(c));
  return atlas;
}

}  // namespace benthic
