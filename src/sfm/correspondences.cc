#include "benthic/sfm/correspondences.h"

#include "benthic/camera/rig.h"
#include "benthic/core/error.h"
#include "benthic/core/intrinsics_source.h"

namespace benthic {
namespace {

std::vector<Eigen::Vector2d> KeypointPositions(const Keypoints& keypoints) {
  std::vector<Eigen::Vector2d> points(keypoints.rows);
  for (int i = 0; i < keypoints.rows; ++i) {
    points[i] = {keypoints.data[i * keypoints.cols], keypoints.data[i * keypoints.cols + 1]};
  }
  return points;
}

std::vector<float> KeypointScales(const Keypoints& keypoints) {
  std::vector<float> scales(keypoints.rows);
  for (int i = 0; i < keypoints.rows; ++i) scales[i] = keypoints.Scale(i);
  return scales;
}

void ReadFrames(const Database& db, bool stereo, SfmInput& input) {
  if (!stereo) {
    // Every image its own frame; the frame id is the image id.
    for (auto& [id, image] : input.images) {
      image.frame_id = FrameId(id.value);
      input.frames[image.frame_id] = SfmFrame{image.frame_id, RigId(), {{id, Rigid3d()}}};
    }
    return;
  }
  const std::map<RigId, StereoRig> rigs = ReadStereoRigs(db);
  if (rigs.empty()) {
    throw BadInput(db.Path() + ": stereo structure from motion needs a calibrated rig, and this "
                   "project has none (a mono project): use --mode mono");
  }
  for (const auto& [id, rig] : rigs) input.right_from_left[id] = rig.right_from_left;
  for (const FrameRow& row : db.ReadFrames()) {
    if (!row.rig_id.Valid() || !row.right_image_id.Valid()) continue;
    const auto left = input.images.find(row.left_image_id);
    const auto right = input.images.find(row.right_image_id);
    if (left == input.images.end() || right == input.images.end()) continue;
    const auto rig = input.right_from_left.find(row.rig_id);
    if (rig == input.right_from_left.end()) {
      throw BadInput(db.Path() + ": frame " + row.name + " refers to rig " +
                     std::to_string(row.rig_id.value) + ", which is not in the rigs table");
    }
    left->second.frame_id = row.frame_id;
    right->second.frame_id = row.frame_id;
    input.frames[row.frame_id] = SfmFrame{
        row.frame_id, row.rig_id, {{row.left_image_id, Rigid3d()}, {row.right_image_id, rig->second}}};
  }
  // Images outside any stereo frame take no part in stereo mode.
  std::erase_if(input.images, [](const auto& entry) { return !entry.second.frame_id.Valid(); });
}

void ReadPairs(const Database& db, const CorrespondenceOptions& options, SfmInput& input) {
  for (const std::int64_t pair_id : db.ReadTwoViewGeometryPairIds()) {
    const auto [a, b] = ImageIdsFromPairId(pair_id);
    if (!input.images.count(a) || !input.images.count(b)) continue;
    const auto geometry = db.ReadTwoViewGeometry(a, b);
    if (!geometry || static_cast<int>(geometry->inliers.size()) < options.min_inliers) continue;
    SfmPair pair{a, b, geometry->inliers, std::nullopt};
    if (geometry->config == TwoViewConfig::kCalibrated) {
      const auto& q = geometry->qvec;
      const auto& t = geometry->tvec;
      pair.b_from_a = Rigid3d(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(),
                              Eigen::Vector3d(t[0], t[1], t[2]));
    }
    const std::size_t na = input.images.at(a).keypoints.size();
    const std::size_t nb = input.images.at(b).keypoints.size();
    for (const auto& [i, j] : pair.matches) {
      if (i >= na || j >= nb) {
        throw BadInput(db.Path() + ": the matches of images " + std::to_string(a.value) + " and " +
                       std::to_string(b.value) + " refer to keypoints that do not exist (were "
                       "the features extracted again after matching? rerun benthic-match --force)");
      }
    }
    input.pairs.push_back(std::move(pair));
  }
}

}  // namespace

SfmInput ReadSfmInput(const Database& db, bool stereo, const CorrespondenceOptions& options) {
  SfmInput input;
  input.stereo = stereo;
  for (const CameraRow& row : db.ReadCameras()) {
    input.cameras.emplace(row.camera_id, FromCameraRow(row, db.Path()));
    if (IntrinsicsAreGuessed(db, row)) input.guessed.insert(row.camera_id);
  }
  for (const ImageRow& row : db.ReadImages()) {
    const auto keypoints = db.ReadKeypoints(row.image_id);
    if (!keypoints || keypoints->rows == 0) continue;
    input.images[row.image_id] =
        SfmImage{row.image_id, row.camera_id, FrameId(), row.name, KeypointPositions(*keypoints),
                 KeypointScales(*keypoints)};
  }
  ReadFrames(db, stereo, input);
  ReadPairs(db, options, input);
  return input;
}

}  // namespace benthic
