// heatmap.png: a top-down orthographic render of the error-coloured model over the ground
// truth's footprint or the model's own (our own z-buffer rasteriser: per-pixel interpolated
// vertex errors, shaded by the face's slope), with a colour bar labelled in metres (a built-in
// 5x7 pixel font).
#include <algorithm>
#include <cmath>
#include <limits>

#include "benthic/eval/colour_map.h"
#include "benthic/eval/report.h"
#include "benthic/image/image_io.h"

namespace benthic {
namespace {

constexpr int kBarPanel = 130;  // pixels right of the map for the colour bar
constexpr int kGlyphScale = 2;

// 5x7 glyphs, one 5-bit row each (most significant bit on the left).
struct Glyph {
  char c;
  std::uint8_t rows[7];
};
constexpr Glyph kFont[] = {
    {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},
    {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {30, 1, 1, 14, 1, 1, 30}},
    {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},
    {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},
    {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
    {'.', {0, 0, 0, 0, 0, 12, 12}},      {'m', {0, 0, 26, 21, 21, 21, 21}},
    {'>', {8, 4, 2, 1, 2, 4, 8}},        {'=', {0, 0, 31, 0, 31, 0, 0}}};

struct Canvas {
  Raster raster;
  void Set(int x, int y, const Eigen::Vector3f& c) {
    if (x < 0 || y < 0 || x >= raster.width || y >= raster.height) return;
    std::uint8_t* p = &raster.rgb[3 * (static_cast<std::size_t>(y) * raster.width + x)];
    for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.f, 1.f) * 255));
  }
  void Text(int x, int y, const std::string& text) {
    for (char c : text) {
      for (const Glyph& g : kFont) {
        if (g.c != c) continue;
        for (int row = 0; row < 7 * kGlyphScale; ++row) {
          for (int col = 0; col < 5 * kGlyphScale; ++col) {
            if (g.rows[row / kGlyphScale] & (16 >> (col / kGlyphScale))) {
              Set(x + col, y + row, Eigen::Vector3f::Zero());
            }
          }
        }
      }
      x += 6 * kGlyphScale;
    }
  }
};

// Maps world x, y to pixel coordinates (x right, y down = world -y).
// Only the map's own pixels are drawn: x in [0, x_end), y in [y_begin, y_end) (a model larger
// than the footprint stays off the colour bar and the margins).
struct View {
  Eigen::Vector2d min;
  double pixels_per_metre = 1;
  int height = 0;
  int x_end = 0, y_begin = 0, y_end = 0;
  Eigen::Vector2d Pixel(const Eigen::Vector3d& p) const {
    return {(p.x() - min.x()) * pixels_per_metre, height - (p.y() - min.y()) * pixels_per_metre};
  }
  bool Inside(int x, int y) const { return x >= 0 && x < x_end && y >= y_begin && y < y_end; }
};

Eigen::Vector3f Shade(const Eigen::Vector3f& colour, const Eigen::Vector3d& normal) {
  static const Eigen::Vector3d light = Eigen::Vector3d(-0.4, 0.4, 1).normalized();
  const double lambert = std::abs(normal.dot(light));
  return colour * static_cast<float>(0.55 + 0.45 * lambert);
}

Eigen::Vector3f ColourOf(double error, double clip) {
  return std::isnan(error) ? Eigen::Vector3f::Constant(0.5f) : ErrorColour(error, clip);
}

// `v` as an int within [low, high] (NaN gives `low`).
int ClampedPixel(double v, int low, int high) {
  if (!(v >= low)) return low;
  if (v > high) return high;
  return static_cast<int>(v);
}

void DrawTriangle(Canvas& canvas, std::vector<float>& depth, const View& view, const Model& m,
                  const Eigen::Vector3i& f, const std::vector<double>& errors, double clip) {
  const Eigen::Vector3d& a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
  const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
  if (!normal.allFinite()) return;
  const Eigen::Vector2d pa = view.Pixel(a), pb = view.Pixel(b), pc = view.Pixel(c);
  const double area = (pb - pa).x() * (pc - pa).y() - (pb - pa).y() * (pc - pa).x();
  if (std::abs(area) < 1e-12) return;
  // Clamped before the conversion: a vertex far outside the view (1e9 m away) has a pixel
  // coordinate no int holds.
  const int x0 = ClampedPixel(std::floor(std::min({pa.x(), pb.x(), pc.x()})), 0, view.x_end);
  const int x1 = ClampedPixel(std::ceil(std::max({pa.x(), pb.x(), pc.x()})), -1, view.x_end - 1);
  const int y0 =
      ClampedPixel(std::floor(std::min({pa.y(), pb.y(), pc.y()})), view.y_begin, view.y_end);
  const int y1 =
      ClampedPixel(std::ceil(std::max({pa.y(), pb.y(), pc.y()})), view.y_begin - 1, view.y_end - 1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const auto edge = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        return ((v - u).x() * (p - u).y() - (v - u).y() * (p - u).x()) / area;
      };
      const double wa = edge(pb, pc), wb = edge(pc, pa), wc = edge(pa, pb);
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const float z = static_cast<float>(wa * a.z() + wb * b.z() + wc * c.z());
      float& stored = depth[static_cast<std::size_t>(y) * canvas.raster.width + x];
      if (z <= stored) continue;  // seen from above: the highest surface wins
      stored = z;
      const double e0 = errors[f[0]], e1 = errors[f[1]], e2 = errors[f[2]];
      const double error = std::isnan(e0) || std::isnan(e1) || std::isnan(e2)
                               ? std::numeric_limits<double>::quiet_NaN()
                               : wa * e0 + wb * e1 + wc * e2;
      canvas.Set(x, y, Shade(ColourOf(error, clip), normal));
    }
  }
}

void DrawPoints(Canvas& canvas, std::vector<float>& depth, const View& view, const Model& m,
                const std::vector<double>& errors, double clip) {
  const int radius = std::max(1, canvas.raster.width / 400);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector2d p = view.Pixel(m.vertices[i]);
    // Far outside the view (or not finite): nothing to draw, and no int holds its pixel.
    if (!(p.x() > -radius - 1 && p.x() < view.x_end + radius + 1 &&
          p.y() > view.y_begin - radius - 1 && p.y() < view.y_end + radius + 1)) {
      continue;
    }
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = static_cast<int>(p.x()) + dx, y = static_cast<int>(p.y()) + dy;
        if (!view.Inside(x, y)) continue;
        float& stored = depth[static_cast<std::size_t>(y) * canvas.raster.width + x];
        if (m.vertices[i].z() <= stored) continue;
        stored = static_cast<float>(m.vertices[i].z());
        canvas.Set(x, y, ColourOf(errors[i], clip));
      }
    }
  }
}

std::string Metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

void DrawColourBar(Canvas& canvas, int map_width, double clip) {
  const int x0 = map_width + 16, width = 22;
  const int top = 40, bottom = canvas.raster.height - 30;
  for (int y = top; y <= bottom; ++y) {
    const double error = clip * (bottom - y) / std::max(1, bottom - top);
    for (int x = x0; x < x0 + width; ++x) canvas.Set(x, y, ErrorColour(error, clip));
  }
  for (int t = 0; t <= 4; ++t) {
    const int y = bottom - (bottom - top) * t / 4;
    for (int x = x0 + width; x < x0 + width + 5; ++x) canvas.Set(x, y, Eigen::Vector3f::Zero());
    canvas.Text(x0 + width + 8, y - 7, (t == 4 ? ">=" : "") + Metres(clip * t / 4));
  }
  canvas.Text(x0, top - 26, "m");
}

}  // namespace

Raster RenderHeatmap(const Model& aligned_model, const std::vector<double>& vertex_errors,
                     double clip, int size, const std::optional<Eigen::AlignedBox2d>& footprint) {
  Eigen::Vector2d lo = aligned_model.vertices.front().head<2>(), hi = lo;
  for (const auto& v : aligned_model.vertices) {
    lo = lo.cwiseMin(v.head<2>());
    hi = hi.cwiseMax(v.head<2>());
  }
  if (footprint && !footprint->isEmpty()) {
    lo = footprint->min();
    hi = footprint->max();
  }
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(1e-9);
  View view;
  view.min = lo;
  view.pixels_per_metre = (size - 1) / extent.maxCoeff();
  const int map_width = static_cast<int>(std::ceil(extent.x() * view.pixels_per_metre)) + 1;
  const int map_height = static_cast<int>(std::ceil(extent.y() * view.pixels_per_metre)) + 1;
  Canvas canvas;
  canvas.raster.width = map_width + kBarPanel;
  canvas.raster.height = std::max(map_height, 240);
  canvas.raster.rgb.assign(static_cast<std::size_t>(canvas.raster.width) * canvas.raster.height * 3, 255);
  view.height = canvas.raster.height - (canvas.raster.height - map_height) / 2;  // centred
  view.x_end = map_width;
  view.y_begin = view.height - map_height;
  view.y_end = view.height;
  std::vector<float> depth(static_cast<std::size_t>(canvas.raster.width) * canvas.raster.height,
                           -std::numeric_limits<float>::infinity());
  if (aligned_model.IsMesh()) {
    for (const auto& f : aligned_model.faces) {
      DrawTriangle(canvas, depth, view, aligned_model, f, vertex_errors, clip);
    }
  } else {
    DrawPoints(canvas, depth, view, aligned_model, vertex_errors, clip);
  }
  DrawColourBar(canvas, map_width, clip);
  return canvas.raster;
}

void WriteHeatmap(const std::string& path, const Raster& raster) {
  WriteImage8(path, raster.rgb.data(), raster.width, raster.height, 3);
}

}  // namespace benthic
