// Reading a model by its kind, and the checks every model passes.
#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/eval/model.h"
#include "benthic/geometry/obj.h"
#include "benthic/geometry/ply.h"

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

}  // namespace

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
  return model;
}

}  // namespace benthic
