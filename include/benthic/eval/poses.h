#pragma once
// Camera poses on both sides: the model's from a COLMAP images.txt (cam_from_world per image),
// the ground truth's from benthic-synth's gt/poses.txt (rig_from_world per frame, the rig frame
// being the left camera). An image matches frame N when the last number in its name is N and
// its name has "left" in it (left/0007.png), or "right" when the true rig is known
// (right_from_left from gt/true_calibration.yaml): the right camera's true pose is
// right_from_left * rig_from_world.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "benthic/camera/rigid3d.h"
#include "benthic/eval/similarity.h"

namespace benthic {

struct NamedPose {
  std::string name;         // COLMAP image name, or the frame number for the ground truth
  Rigid3d cam_from_world;
};

// The images of a COLMAP images.txt in file order, read alone (model/colmap_model.h's
// ReadColmapImagesText; the lines of 2D points are passed over).
std::vector<NamedPose> ReadColmapImages(const std::string& path);
// gt/poses.txt (model/poses_file.h) as frame number -> rig_from_world.
std::map<int, Rigid3d> ReadGroundTruthPoses(const std::string& path);

struct PosePair {
  std::string name;
  int frame = 0;
  Rigid3d model_cam_from_world;
  Rigid3d gt_cam_from_world;
};
std::vector<PosePair> MatchPoses(const std::vector<NamedPose>& model,
                                 const std::map<int, Rigid3d>& gt,
                                 const std::optional<Rigid3d>& right_from_left = std::nullopt);

// The camera centre in world coordinates.
Eigen::Vector3d CameraCentre(const Rigid3d& cam_from_world);

struct PoseErrors {
  std::size_t cameras = 0;
  double position_mean = 0, position_median = 0, position_max = 0;  // metres
  double position_rmse = 0;                                          // metres
  double rotation_mean = 0, rotation_median = 0, rotation_max = 0;  // degrees
  // The scale of a similarity fitted from the model's camera centres to the true ones, however
  // the model was aligned: how far off the model's own scale is (a stereo model whose
  // calibrated baseline is 1 % long is 1 % too large: 0.990). 0 when it cannot be fitted.
  double similarity_scale = 0;
};
// Errors of the model's cameras after mapping them into the ground truth's frame with
// gt_from_model: the centre distance and the angle between the camera orientations.
PoseErrors ComparePoses(const std::vector<PosePair>& pairs, const Sim3d& gt_from_model);

}  // namespace benthic
