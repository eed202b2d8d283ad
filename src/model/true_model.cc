#include "benthic/model/true_model.h"

#include <cctype>
#include <filesystem>

#include "benthic/camera/calibration.h"
#include "benthic/core/error.h"
#include "benthic/model/poses_file.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

// The number a frame's name holds ("0007" -> 7); -1 without one.
long FrameNumber(const std::string& name) {
  std::size_t end = name.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(name[begin - 1]))) --begin;
  return begin == end ? -1 : std::stol(name.substr(begin, end - begin));
}

ModelImage ImageOf(const ImageRow& row, const Rigid3d& cam_from_world) {
  ModelImage image;
  image.image_id = row.image_id;
  image.camera_id = row.camera_id;
  image.name = row.name;
  image.cam_from_world = cam_from_world;
  return image;
}

}  // namespace

Reconstruction TruePoseModel(const Project& project, const std::string& survey_dir) {
  const std::string poses_path = (fs::path(survey_dir) / "gt/poses.txt").string();
  const std::string rig_path = (fs::path(survey_dir) / "gt/true_calibration.yaml").string();
  const std::vector<Rigid3d> poses = ReadSynthPoses(poses_path);
  if (poses.empty()) throw BadInput(poses_path + ": no frames (is it a benthic-synth survey?)");
  const StereoRig truth = ReadStereoCalibration({rig_path}, "m");
  std::map<ImageId, ImageRow> images;
  for (const ImageRow& row : project.Db().ReadImages()) images.emplace(row.image_id, row);
  Reconstruction model;
  for (const FrameRow& frame : project.Db().ReadFrames()) {
    if (!frame.right_image_id.Valid()) continue;
    const long number = FrameNumber(frame.name);
    if (number < 0 || number >= static_cast<long>(poses.size())) {
      throw BadInput(poses_path + ": has no frame " + std::to_string(number) + " for the frame '" +
                     frame.name + "' of the project " + project.Dir());
    }
    const ImageRow& left = images.at(frame.left_image_id);
    const ImageRow& right = images.at(frame.right_image_id);
    const Rigid3d& rig_from_world = poses[static_cast<std::size_t>(number)];
    model.images.emplace(left.image_id, ImageOf(left, rig_from_world));
    model.images.emplace(right.image_id, ImageOf(right, truth.right_from_left * rig_from_world));
    for (const auto& [row, camera] : {std::pair{&left, &truth.left}, {&right, &truth.right}}) {
      Camera c = *camera;
      c.camera_id = row->camera_id;
      model.cameras[c.camera_id] = c;
    }
    ModelRig& rig = model.rigs[frame.rig_id];
    rig = {frame.rig_id, left.camera_id, right.camera_id, truth.right_from_left};
    model.frames[frame.frame_id] = {frame.frame_id, frame.rig_id, left.image_id, right.image_id,
                                    rig_from_world};
  }
  if (model.images.empty()) {
    throw BadInput(project.Dir() + ": the project has no stereo frames to pose from " + poses_path);
  }
  return model;
}

}  // namespace benthic
