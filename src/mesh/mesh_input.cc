// The input cloud of benthic-mesh, read and checked (mesh_input.h).
#include "benthic/mesh/mesh_input.h"

#include <cmath>
#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

void CheckNotAMesh(const std::string& path) {
  const PlyData header = ReadPlyHeader(path);
  const PlyElement* faces = header.Find("face");
  if (faces != nullptr && faces->count > 0) {
    throw BadInput(path + ": a mesh (" + std::to_string(faces->count) + " faces), not a point "
                   "cloud: benthic-mesh meshes an oriented point cloud; give --points the cloud "
                   "the mesh was made from (benthic-mvs writes dense/fused.ply)");
  }
}

// Unit normals (a cloud's may have any length), or BadInput naming the file.
void CheckNormals(PointCloud& cloud, const std::string& path) {
  const std::string how =
      " Both methods need oriented points: benthic-mvs writes them (dense/fused.ply), as does "
      "COLMAP's stereo_fusion; for another cloud, estimate normals oriented towards the "
      "cameras or scanner (e.g. Open3D's estimate_normals and "
      "orient_normals_towards_camera_location) and save them as nx, ny, nz";
  if (!cloud.HasNormals()) throw BadInput(path + ": the points have no normals (nx, ny, nz)." + how);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float norm = cloud.normals[i].norm();
    if (!std::isfinite(norm) || norm < 1e-6f) {
      throw BadInput(path + ": point " + std::to_string(i) + " has " +
                     (std::isfinite(norm) ? "a zero" : "a non-finite") + " normal." + how);
    }
    cloud.normals[i] /= norm;
  }
}

}  // namespace

PointCloud ReadMeshInput(const std::string& path,
                         const std::string& missing_hint) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw BadInput(path + ": no such point cloud" + (missing_hint.empty() ? "" : ": " + missing_hint));
  }
  if (!LooksLikePly(path)) {
    throw BadInput(path + ": not a PLY file (it does not start with 'ply'); benthic-mesh reads "
                   "PLY point clouds");
  }
  CheckNotAMesh(path);
  PointCloud cloud = ReadPointCloud(path);  // refuses non-finite coordinates, naming the file
  if (cloud.size() == 0) throw BadInput(path + ": the cloud has no points: nothing to mesh");
  if (cloud.HasScales()) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!(std::isfinite(cloud.scales[i]) && cloud.scales[i] > 0)) {
        throw BadInput(path + ": point " + std::to_string(i) + " has the scale " +
                       std::to_string(cloud.scales[i]) + " (must be a positive number of metres)");
      }
    }
  }
  CheckNormals(cloud, path);
  return cloud;
}

}  // namespace benthic
