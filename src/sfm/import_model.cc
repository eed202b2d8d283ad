// A COLMAP sparse model mapped onto a project's ids (import_model.h).
#include "benthic/sfm/import_model.h"

#include <map>
#include <vector>

#include "benthic/camera/rig.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/model/colmap_model.h"

namespace benthic {
namespace {

// Up to five names, then how many more.
std::string FewNames(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 5;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) {
    out += (i == 0 ? "" : ", ") + names[i];
  }
  if (names.size() > kShown) out += " and " + std::to_string(names.size() - kShown) + " more";
  return out;
}

// The project image of every model image, by name.
std::map<ImageId, ImageRow> MatchImages(const Reconstruction& colmap, const Database& db,
                                        const std::string& dir) {
  std::map<std::string, ImageRow> project;
  for (const ImageRow& row : db.ReadImages()) project.emplace(row.name, row);
  std::map<ImageId, ImageRow> rows;
  std::map<std::string, ImageId> seen;
  std::vector<std::string> missing;
  for (const auto& [id, image] : colmap.images) {
    const auto [first, added] = seen.emplace(image.name, id);
    if (!added) {
      throw BadInput(dir + ": images " + IdText(first->second) + " and " + IdText(id) +
                     " of the model are both named " + image.name);
    }
    const auto row = project.find(image.name);
    if (row == project.end()) {
      missing.push_back(image.name);
    } else {
      rows.emplace(id, row->second);
    }
  }
  if (!missing.empty()) {
    throw BadInput(dir + ": " + std::to_string(missing.size()) + " of the model's " +
                   std::to_string(colmap.images.size()) + " images are not in the project " +
                   db.Path() + ": " + FewNames(missing) +
                   "; the model must be made from the project's images, named as in its images "
                   "table (relative to the image root)");
  }
  return rows;
}

// The project camera of every model camera that has images.
std::map<CameraId, CameraId> MatchCameras(const Reconstruction& colmap,
                                          const std::map<ImageId, ImageRow>& rows,
                                          const std::string& dir) {
  std::map<CameraId, CameraId> ids;
  std::map<CameraId, std::string> example;  // an image of each model camera
  for (const auto& [id, image] : colmap.images) {
    const CameraId project_camera = rows.at(id).camera_id;
    const auto [first, added] = ids.emplace(image.camera_id, project_camera);
    if (!added && first->second != project_camera) {
      throw BadInput(dir + ": model camera " + IdText(image.camera_id) +
                     " holds images of two project cameras: " + example[image.camera_id] +
                     " (project camera " + IdText(first->second) + ") and " + image.name +
                     " (project camera " + IdText(project_camera) +
                     "); benthic keeps one camera per project camera: run COLMAP with the "
                     "project's cameras (its database) or one camera per folder");
    }
    example.emplace(image.camera_id, image.name);
  }
  std::map<CameraId, CameraId> model_camera_of;
  for (const auto& [model_camera, project_camera] : ids) {
    const auto [first, added] = model_camera_of.emplace(project_camera, model_camera);
    if (!added) {
      throw BadInput(dir + ": model cameras " + IdText(first->second) + " and " + IdText(model_camera) +
                     " (images " + example[first->second] + " and " + example[model_camera] +
                     ") are both project camera " + IdText(project_camera) +
                     "; benthic keeps one camera per project camera: run COLMAP with the "
                     "project's cameras (its database) or one camera per folder");
    }
  }
  return ids;
}

// A model camera must have its project camera's image size: another size means the model was
// made from resized images, whose 2D points and intrinsics do not fit the project's images.
void CheckImageSizes(const Reconstruction& colmap, const std::map<CameraId, CameraId>& ids,
                     const Database& db, const std::string& dir) {
  std::map<CameraId, CameraRow> project;
  for (const CameraRow& row : db.ReadCameras()) project.emplace(row.camera_id, row);
  for (const auto& [model_camera, project_camera] : ids) {
    const Camera& camera = colmap.cameras.at(model_camera);
    const auto row = project.find(project_camera);
    Ensure(row != project.end(), db.Path() + ": an image refers to a missing camera");
    if (camera.width != row->second.width || camera.height != row->second.height) {
      throw BadInput(
          dir + ": model camera " + IdText(model_camera) + " is " + std::to_string(camera.width) +
          " x " + std::to_string(camera.height) + " pixels, but its images' project camera " +
          IdText(project_camera) + " is " + std::to_string(row->second.width) + " x " +
          std::to_string(row->second.height) + ": the model was made from images of another size");
    }
  }
}

// The model with the project's image and camera ids (its rigs and frames are dropped: they
// are rebuilt from the project).
Reconstruction Remap(Reconstruction colmap, const std::map<ImageId, ImageRow>& rows,
                     const std::map<CameraId, CameraId>& camera_ids) {
  Reconstruction model;
  for (const auto& [model_camera, project_camera] : camera_ids) {
    Camera camera = std::move(colmap.cameras.at(model_camera));
    camera.camera_id = project_camera;
    model.cameras.emplace(project_camera, std::move(camera));
  }
  for (auto& [id, image] : colmap.images) {
    image.image_id = rows.at(id).image_id;
    image.camera_id = camera_ids.at(image.camera_id);
    model.images.emplace(image.image_id, std::move(image));
  }
  for (auto& [id, point] : colmap.points) {
    for (TrackElement& element : point.track) element.image_id = rows.at(element.image_id).image_id;
    model.points.emplace(id, std::move(point));
  }
  return model;
}

// The number of images whose 2D points cannot be the project's keypoints (another count).
std::size_t WarnAboutKeypoints(const Database& db, const Reconstruction& model) {
  std::map<ImageId, int> keypoints;
  for (const auto& [id, count] : db.ReadKeypointCounts()) keypoints[id] = count;
  std::vector<std::string> names;
  std::string example;
  for (const auto& [id, image] : model.images) {
    const auto found = keypoints.find(id);
    const int count = found == keypoints.end() ? -1 : found->second;
    if (count == static_cast<int>(image.points2d.size())) continue;
    if (names.empty()) {
      example = image.name + ": " + std::to_string(image.points2d.size()) + " 2D points, " +
                (count < 0 ? "no keypoints" : std::to_string(count) + " keypoints");
    }
    names.push_back(image.name);
  }
  if (!names.empty()) {
    spdlog::warn(
        "{} of the {} imported images have another number of 2D points than the "
        "project has keypoints ({}): their 2D points are not the project's keypoints, "
        "so the model's tracks do not refer to the project's features and matches",
        names.size(), model.images.size(), example);
  }
  return names.size();
}

void AddStereoFrames(const Database& db, Reconstruction& model, ImportSummary& summary) {
  const std::map<RigId, StereoRig> rigs = ReadStereoRigs(db);
  double calibrated = 0;
  for (const FrameRow& row : db.ReadFrames()) {
    if (!row.rig_id.Valid() || !row.right_image_id.Valid()) continue;
    const auto left = model.images.find(row.left_image_id);
    if (left == model.images.end() || model.images.count(row.right_image_id) == 0) continue;
    const auto rig = rigs.find(row.rig_id);
    if (rig == rigs.end()) {
      throw BadInput(db.Path() + ": frame " + IdText(row.frame_id) + " (" + row.name +
                     ") refers to rig " + IdText(row.rig_id) + ", which has no cameras");
    }
    model.frames[row.frame_id] = ModelFrame{row.frame_id, row.rig_id, row.left_image_id,
                                            row.right_image_id, left->second.cam_from_world};
    model.rigs.try_emplace(
        row.rig_id, ModelRig{row.rig_id, rig->second.left.camera_id, rig->second.right.camera_id,
                             rig->second.right_from_left});
    calibrated += rig->second.BaselineM();
  }
  summary.num_frames = model.frames.size();
  summary.mean_frame_baseline = MeanFrameBaseline(model);
  summary.mean_calibrated_baseline_m =
      model.frames.empty() ? 0.0 : calibrated / static_cast<double>(model.frames.size());
}

}  // namespace

Reconstruction ImportColmapModel(const Database& db, const std::string& dir,
                                 ImportSummary* summary) {
  Reconstruction colmap = ReadColmapModel(dir);
  const std::map<ImageId, ImageRow> rows = MatchImages(colmap, db, dir);
  const std::map<CameraId, CameraId> camera_ids = MatchCameras(colmap, rows, dir);
  CheckImageSizes(colmap, camera_ids, db, dir);
  Reconstruction model = Remap(std::move(colmap), rows, camera_ids);
  ImportSummary local;
  ImportSummary& s = summary != nullptr ? *summary : local;
  s = ImportSummary{};
  s.num_images = model.images.size();
  s.num_keypoint_mismatches = WarnAboutKeypoints(db, model);
  AddStereoFrames(db, model, s);
  return model;
}

double MeanFrameBaseline(const Reconstruction& model) {
  if (model.frames.empty()) return 0.0;
  const auto centre = [&model](ImageId id) {
    const auto image = model.images.find(id);
    Ensure(image != model.images.end(), "a frame's image " + IdText(id) + " is not in the model");
    return CentreOf(image->second.cam_from_world);
  };
  double sum = 0;
  for (const auto& [id, frame] : model.frames) {
    sum += (centre(frame.left_image_id) - centre(frame.right_image_id)).norm();
  }
  return sum / static_cast<double>(model.frames.size());
}

}  // namespace benthic
