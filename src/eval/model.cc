// Reading a model by its kind, and the checks every model passes.
#include <filesystem>
#include <limits>

#include "benthic/core/error.h"
#include "benthic/eval/model.h"
#include "benthic/geometry/obj.h"
#include "benthic/geometry/ply.h"
#include "benthic/image/image.h"
#include "benthic/image/sampling.h"

#include <spdlog/spdlog.h>

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// What every model must be beyond what its reader checks.
void CheckNotEmpty(const Model& model) {
  if (model.vertices.empty()) {
    throw BadInput(model.path + ": the model is empty (no vertices)");
  }
}

// The images of an OBJ's materials, or none (with a warning) when one cannot be read.
std::vector<TextureImage> ReadTextures(const Model& model) {
  std::vector<TextureImage> textures;
  bool any = false;
  for (const Material& m : model.materials) {
    if (m.diffuse_map.empty()) {
      textures.emplace_back();  // no texture: no colour
      continue;
    }
    any = true;
    const std::string path = (fs::path(model.path).parent_path() / m.diffuse_map).string();
    try {
      const Image image = ReadImage(path);
      TextureImage t{image.Width(), image.Height(), {}};
      const int c = image.Channels();
      t.rgb.resize(3 * static_cast<std::size_t>(t.width) * t.height);
      for (std::size_t i = 0; i < t.rgb.size() / 3; ++i) {
        for (int k = 0; k < 3; ++k) t.rgb[3 * i + k] = image.Pixels()[c * i + (c >= 3 ? k : 0)];
      }
      textures.push_back(std::move(t));
    } catch (const BadInput& e) {
      spdlog::warn("{}: its texture cannot be read ({}); the model is measured without colour",
                   model.path, e.what());
      return {};
    }
  }
  return any ? textures : std::vector<TextureImage>{};
}

}  // namespace

Eigen::Vector3f TextureColour(const TextureImage& texture, const Eigen::Vector2f& uv) {
  if (texture.width == 0) return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  const PixelGrid<float> grid{texture.rgb.data(), texture.width, texture.height, 3};
  // Texel (i, j) is centred at ((i + 0.5) / W, 1 - (j + 0.5) / H): COLMAP's pixel convention.
  const Eigen::Vector2d pixel(uv.x() * texture.width, (1 - uv.y()) * texture.height);
  return {static_cast<float>(SampleClamped(grid, pixel, 0)),
          static_cast<float>(SampleClamped(grid, pixel, 1)),
          static_cast<float>(SampleClamped(grid, pixel, 2))};
}

Model ReadModel(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw BadInput(path + ": no such file (or not a regular file)");
  }
  const std::string name = Lower(fs::path(path).filename().string());
  const std::string extension = Lower(fs::path(path).extension().string());
  Model model;
  if (LooksLikePly(path)) {
    static_cast<TriangleMesh&>(model) = ReadMeshPly(path);
  } else if (extension == ".ply") {
    throw BadInput(path + ": not a PLY file (it does not start with 'ply')");
  } else if (extension == ".obj") {
    static_cast<TriangleMesh&>(model) = ReadObj(path);
  } else if (name == "points3d.txt") {
    model = ReadColmapPoints(path);
  } else {
    throw BadInput(path + ": not a PLY or OBJ file (nor a COLMAP points3D.txt); benthic-eval "
                   "reads meshes and point clouds as .ply or .obj");
  }
  model.path = path;
  CheckNotEmpty(model);
  if (model.HasUvs() && !model.materials.empty()) model.textures = ReadTextures(model);
  return model;
}

}  // namespace benthic
