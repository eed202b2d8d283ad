// Reading a model by its kind, and the checks every model passes.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "benthic/core/error.h"
#include "benthic/eval/model.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string FirstBytes(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

void CheckModel(const Model& model) {
  if (model.vertices.empty()) {
    throw BadInput(model.path + ": the model is empty (no vertices)");
  }
  for (std::size_t i = 0; i < model.vertices.size(); ++i) {
    if (!model.vertices[i].allFinite()) {
      throw BadInput(model.path + ": vertex " + std::to_string(i) +
                     " has a non-finite coordinate (NaN or infinity); remove it first");
    }
  }
  const int n = static_cast<int>(model.vertices.size());
  for (std::size_t i = 0; i < model.faces.size(); ++i) {
    const Eigen::Vector3i& f = model.faces[i];
    if (f.minCoeff() < 0 || f.maxCoeff() >= n) {
      throw BadInput(model.path + ": triangle " + std::to_string(i) +
                     " refers to a vertex that does not exist (the file has " +
                     std::to_string(n) + " vertices)");
    }
  }
}

}  // namespace

Model ReadModel(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw BadInput(path + ": no such file (or not a regular file)");
  }
  const std::string name = Lower(fs::path(path).filename().string());
  const std::string extension = Lower(fs::path(path).extension().string());
  Model model;
  if (FirstBytes(path, 3) == "ply") {
    model = ReadPly(path);
  } else if (extension == ".ply") {
    throw BadInput(path + ": not a PLY file (it does not start with 'ply')");
  } else if (extension == ".obj") {
    model = ReadObj(path);
  } else if (name == "points3d.txt") {
    model = ReadColmapPoints(path);
  } else {
    throw BadInput(path + ": not a PLY or OBJ file (nor a COLMAP points3D.txt); benthic-eval "
                   "reads meshes and point clouds as .ply or .obj");
  }
  CheckModel(model);
  return model;
}

}  // namespace benthic
