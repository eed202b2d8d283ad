// Vertices plus seeded uniform area samples.
#include "benthic/eval/sampling.h"

#include <algorithm>
#include <limits>
#include <random>

namespace benthic {
namespace {

double TriangleArea(const Model& m, const Eigen::Vector3i& f) {
  return 0.5 * (m.vertices[f[1]] - m.vertices[f[0]])
                   .cross(m.vertices[f[2]] - m.vertices[f[0]])
                   .norm();
}

// A uniform number in [0, 1) from 53 bits of the generator: the same on every standard library
// (std::uniform_real_distribution is not specified bit for bit).
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Each vertex's colour from a texture: the mean over its textured faces of the texture at its
// corner (NaN when none is textured).
std::vector<Eigen::Vector3f> VertexTextureColours(const Model& model) {
  std::vector<Eigen::Vector3f> sum(model.vertices.size(), Eigen::Vector3f::Zero());
  std::vector<int> count(model.vertices.size(), 0);
  for (std::size_t f = 0; f < model.faces.size(); ++f) {
    const TextureImage& t = model.textures[model.face_materials[f]];
    if (t.width == 0) continue;
    for (int k = 0; k < 3; ++k) {
      sum[model.faces[f][k]] += TextureColour(t, model.uvs[3 * f + k]);
      ++count[model.faces[f][k]];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v) {
    sum[v] = count[v] ? Eigen::Vector3f(sum[v] / static_cast<float>(count[v]))
                      : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  }
  return sum;
}

}  // namespace

double SurfaceArea(const Model& model) {
  double area = 0;
  for (const auto& f : model.faces) area += TriangleArea(model, f);
  return area;
}

SurfaceSamples SampleSurface(const Model& model, std::size_t area_samples, std::uint64_t seed) {
  SurfaceSamples s;
  s.points = model.vertices;
  s.vertex_count = model.vertices.size();
  const bool textured = model.HasTexture();
  if (textured) {
    s.colours = VertexTextureColours(model);
  } else if (model.HasColour()) {
    s.colours = model.colours;
  }
  if (!model.IsMesh() || area_samples == 0) return s;
  std::vector<double> cumulative(model.faces.size());
  double total = 0;
  for (std::size_t i = 0; i < model.faces.size(); ++i) {
    total += TriangleArea(model, model.faces[i]);
    cumulative[i] = total;
  }
  if (total <= 0) return s;
  std::mt19937_64 rng(seed);
  s.points.reserve(s.points.size() + area_samples);
  for (std::size_t k = 0; k < area_samples; ++k) {
    const double pick = Uniform(rng) * total;
    const std::size_t face = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        model.faces.size() - 1);
    // A uniform point in the triangle: fold the unit square onto it.
    double u = Uniform(rng), v = Uniform(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Eigen::Vector3i& f = model.faces[face];
    const double w = 1 - u - v;
    s.points.push_back(w * model.vertices[f[0]] + u * model.vertices[f[1]] +
                       v * model.vertices[f[2]]);
    if (textured) {
      const Eigen::Vector2f uv = static_cast<float>(w) * model.uvs[3 * face] +
                                 static_cast<float>(u) * model.uvs[3 * face + 1] +
                                 static_cast<float>(v) * model.uvs[3 * face + 2];
      s.colours.push_back(TextureColour(model.textures[model.face_materials[face]], uv));
    } else if (model.HasColour()) {
      s.colours.push_back(static_cast<float>(w) * model.colours[f[0]] +
                          static_cast<float>(u) * model.colours[f[1]] +
                          static_cast<float>(v) * model.colours[f[2]]);
    }
  }
  return s;
}

}  // namespace benthic
