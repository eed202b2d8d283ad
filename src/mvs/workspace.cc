#include "benthic/mvs/workspace.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/image/image_probe.h"
#include "benthic/model/colmap_model.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr std::size_t kMinPointsForRange = 10;

Reconstruction ReadModel(const std::string& sparse) {
  if (!fs::is_directory(sparse)) {
    throw BadInput(sparse + ": no sparse model (the folder is missing): run benthic-sfm first");
  }
  Reconstruction model = ReadColmapModel(sparse);
  if (model.images.empty()) throw BadInput(sparse + ": the sparse model has no registered image");
  return model;
}

// Each model image's row in the project, by id; BadInput when the project has no such image.
std::map<ImageId, std::string> SourcePaths(const Project& project, const Reconstruction& model,
                                           const std::string& sparse, ViewImages images) {
  std::map<ImageId, ImageRow> rows;
  for (const ImageRow& row : project.Db().ReadImages()) rows.emplace(row.image_id, row);
  const std::map<ImageId, std::string> colour = images == ViewImages::kOriginal
                                                    ? std::map<ImageId, std::string>{}
                                                    : project.VariantPaths("colour");
  std::map<ImageId, std::string> paths;
  for (const auto& [id, image] : model.images) {
    const auto row = rows.find(id);
    if (row == rows.end() || row->second.name != image.name) {
      throw BadInput(sparse + "/images.txt: image " + IdText(id) + " (" + image.name +
                     ") is not in the project " + project.Dir() + ": the model belongs to "
                     "another project; rerun benthic-sfm");
    }
    const auto corrected = colour.find(id);
    const std::string path =
        corrected != colour.end() ? corrected->second : project.ImagePath(row->second);
    if (!fs::is_regular_file(path)) {
      throw BadInput(path + ": image " + image.name + " of the sparse model is missing");
    }
    const ImageInfo info = ProbeImage(path);
    const Camera& camera = model.cameras.at(image.camera_id);
    CheckImageSize(path, info.width, info.height,
                   {camera.width, camera.height, "its camera (" + image.name + " in the sparse model)",
                    "the model was made"});
    paths.emplace(id, path);
  }
  return paths;
}

void LinkPartners(const Reconstruction& model, std::vector<DenseView>& views) {
  std::map<ImageId, int> index;
  for (std::size_t i = 0; i < views.size(); ++i) index[views[i].image_id] = static_cast<int>(i);
  for (const auto& [id, frame] : model.frames) {
    const auto l = index.find(frame.left_image_id), r = index.find(frame.right_image_id);
    if (l == index.end() || r == index.end()) continue;
    views[l->second].partner = r->second;
    views[r->second].partner = l->second;
    views[r->second].left = false;
  }
}

double Percentile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(at);
  const double t = at - static_cast<double>(i);
  return i + 1 < sorted.size() ? sorted[i] * (1 - t) + sorted[i + 1] * t : sorted[i];
}

}  // namespace

Camera PinholeOf(const Camera& camera) {
  Camera pinhole;
  pinhole.camera_id = camera.camera_id;
  pinhole.model = CameraModel::kPinhole;
  pinhole.width = camera.width;
  pinhole.height = camera.height;
  pinhole.params = {camera.Fx(), camera.Fy(), camera.Cx(), camera.Cy()};
  return pinhole;
}

DenseInput ReadDenseInput(const Project& project, ViewImages images) {
  DenseInput input;
  input.sparse_dir = (fs::path(project.Dir()) / "sparse").string();
  input.model = ReadModel(input.sparse_dir);
  const std::map<ImageId, std::string> paths =
      SourcePaths(project, input.model, input.sparse_dir, images);
  for (const auto& [id, image] : input.model.images) {
    DenseView view;
    view.image_id = id;
    view.name = image.name;
    view.source_camera = input.model.cameras.at(image.camera_id);
    view.camera = PinholeOf(view.source_camera);
    view.cam_from_world = image.cam_from_world;
    view.source_path = paths.at(id);
    for (const Point3DId p : image.point3d_ids) {
      if (p.Valid()) view.points.push_back(input.model.points.at(p).xyz);
    }
    input.views.push_back(std::move(view));
  }
  LinkPartners(input.model, input.views);
  return input;
}

std::string DenseInputDigest(const DenseInput& input) {
  Digest digest;
  for (const char* file : {"cameras", "images", "points3D"}) {  // text or binary, as read
    for (const char* ext : {".txt", ".bin"}) {
      const fs::path path = fs::path(input.sparse_dir) / (std::string(file) + ext);
      if (fs::exists(path)) digest.UpdateFileStamp(path.string());
    }
  }
  const fs::path rig = fs::path(input.sparse_dir) / "rig.txt";
  if (fs::exists(rig)) digest.UpdateFileStamp(rig.string());
  for (const DenseView& v : input.views) digest.Update(v.name).UpdateFileStamp(v.source_path);
  return digest.Hex();
}

Reconstruction UndistortedModel(const Reconstruction& model) {
  Reconstruction undistorted = model;
  for (auto& [id, camera] : undistorted.cameras) camera = PinholeOf(camera);
  for (auto& [id, image] : undistorted.images) {
    const Camera& source = model.cameras.at(image.camera_id);
    const Camera& pinhole = undistorted.cameras.at(image.camera_id);
    for (Eigen::Vector2d& p : image.points2d) {
      p = ImageFromCamera(pinhole, CameraRayFromImage(source, p));
    }
  }
  return undistorted;
}

std::vector<double> SparseDepths(const DenseView& view) {
  std::vector<double> depths;
  for (const Eigen::Vector3d& x : view.points) {
    const double z = (view.cam_from_world * x).z();
    if (z > 0 && std::isfinite(z)) depths.push_back(z);
  }
  std::sort(depths.begin(), depths.end());
  return depths;
}

DepthRange ViewDepthRange(const DenseView& view, double margin, const DepthRange& fallback) {
  const std::vector<double> depths = SparseDepths(view);
  if (depths.size() < kMinPointsForRange) return fallback;
  return {Percentile(depths, 0.02) * (1 - margin), Percentile(depths, 0.98) * (1 + margin), true};
}

DepthRange SurveyDepthRange(const DenseInput& input, double margin) {
  std::vector<double> depths;
  for (const DenseView& view : input.views) {
    const std::vector<double> d = SparseDepths(view);
    depths.insert(depths.end(), d.begin(), d.end());
  }
  if (depths.size() < kMinPointsForRange) {
    throw BadInput(input.sparse_dir + ": the model has only " + std::to_string(depths.size()) +
                   " points in front of its cameras, too few to bound the depths");
  }
  std::sort(depths.begin(), depths.end());
  return {Percentile(depths, 0.02) * (1 - margin), Percentile(depths, 0.98) * (1 + margin), false};
}

std::vector<int> SelectNeighbours(const DenseInput& input, int view, int count,
                                  double min_angle_deg) {
  const DenseView& ref = input.views.at(view);
  std::map<ImageId, int> index;
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    index[input.views[i].image_id] = static_cast<int>(i);
  }
  const Eigen::Vector3d ref_centre = CentreOf(ref.cam_from_world);
  const double min_angle = min_angle_deg * M_PI / 180.0;
  std::map<int, double> score;
  if (ref.partner >= 0) score[ref.partner] = 0;  // ranked first below
  for (const Point3DId p : input.model.images.at(ref.image_id).point3d_ids) {
    if (!p.Valid()) continue;
    const Point3D& point = input.model.points.at(p);
    const Eigen::Vector3d a = (point.xyz - ref_centre).normalized();
    for (const TrackElement& e : point.track) {
      const auto other = index.find(e.image_id);
      if (other == index.end() || other->second == view) continue;
      const Eigen::Vector3d b =
          (point.xyz - CentreOf(input.views[other->second].cam_from_world)).normalized();
      const double angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
      const double w = std::min(1.0, angle / std::max(min_angle, 1e-9));
      score[other->second] += w * w;
    }
  }
  std::vector<std::pair<double, int>> ranked;
  for (const auto& [other, s] : score) {
    const bool partner = other == ref.partner;
    ranked.push_back({partner ? 1e300 : s, other});
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<int> neighbours;
  for (std::size_t i = 0; i < ranked.size() && static_cast<int>(i) < count; ++i) {
    neighbours.push_back(ranked[i].second);
  }
  return neighbours;
}

}  // namespace benthic
