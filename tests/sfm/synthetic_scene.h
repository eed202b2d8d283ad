#pragma once
// Noise-free correspondences of a stereo survey, for the mapper's exact tests: a rugged strip
// of points, a rig flying along x looking down, each point's projection a keypoint in every
// image that sees it, and matches (stereo, and left-left across nearby frames) from the truth.
#include <algorithm>
#include <random>

#include "benthic/sfm/correspondences.h"

namespace benthic::testing {

struct SyntheticScene {
  SfmInput input;
  std::map<FrameId, Rigid3d> rig_from_world;  // the truth
  std::vector<Eigen::Vector3d> points;
};

struct SceneSpec {
  int frames = 8;
  double step_m = 0.08;          // along x between frames
  double altitude_m = 1.6;
  double baseline_m = 0.25;
  int points = 2500;
  int across = 3;                // frames matched after each frame
  bool stereo = true;
  bool pure_rotation = false;    // mono: every frame at the same centre, turning
  std::vector<int> gap_after;    // no matches across these frame boundaries (separate models)
  bool relative_poses = true;    // the pairs carry their true relative pose (else none)
  // Camera tilts (radians, about x and y, varying from frame to frame). Without them every
  // camera looks straight down, and the focal length cannot be told from the scene's depth
  // (scaling f and every z alike gives the same images): self-calibration needs them.
  double tilt_rad = 0;
  bool distorted = true;         // the cameras' distortion (else none): held distortion tells
                                 // f from depth even without tilts
};

inline Camera TestCamera(CameraId id) {
  Camera c;
  c.camera_id = id;
  c.model = CameraModel::kOpenCv;
  c.width = 800;
  c.height = 600;
  c.params = {700, 702, 400.5, 300.5, -0.05, 0.01, 0.0005, -0.0003};
  return c;
}

inline SyntheticScene MakeScene(const SceneSpec& spec) {
  SyntheticScene scene;
  SfmInput& in = scene.input;
  in.stereo = spec.stereo;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const double length = spec.step_m * (spec.frames - 1) + 2.0;
  for (int i = 0; i < spec.points; ++i) {
    const double x = -1.0 + length * u(rng), y = -0.9 + 1.8 * u(rng);
    scene.points.emplace_back(x, y, 0.3 * std::sin(3 * x) * std::cos(2 * y) + 0.05 * u(rng));
  }
  in.cameras[CameraId(1)] = TestCamera(CameraId(1));
  in.cameras[CameraId(2)] = TestCamera(CameraId(2));
  in.cameras[CameraId(2)].params[0] = 705;
  if (!spec.distorted) {
    for (auto& [id, camera] : in.cameras) std::fill(camera.params.begin() + 4, camera.params.end(), 0.0);
  }
  const Rigid3d right_from_left(Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY())),
                                Eigen::Vector3d(-spec.baseline_m, 0.002, 0.001));
  if (spec.stereo) in.right_from_left[RigId(1)] = right_from_left;
  // Looking down: camera x = world x, camera y = -world y, camera z = -world z.
  const Eigen::Matrix3d down = Eigen::Vector3d(1, -1, -1).asDiagonal();
  std::map<ImageId, std::map<int, std::uint32_t>> keypoint_of;  // point -> keypoint index
  std::int64_t next_image = 1;
  for (int f = 0; f < spec.frames; ++f) {
    const FrameId frame_id(f + 1);
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    Eigen::Vector3d centre(spec.step_m * f, 0.02 * std::sin(f), spec.altitude_m + 0.01 * f);
    if (spec.pure_rotation) {
      centre = Eigen::Vector3d(0, 0, spec.altitude_m);
      turn = Eigen::AngleAxisd(0.02 * f, Eigen::Vector3d::UnitY()).toRotationMatrix();
    } else {
      turn = (Eigen::AngleAxisd(0.01 * std::cos(f), Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(spec.tilt_rad * std::sin(1.3 * f + 0.4), Eigen::Vector3d::UnitX()) *
              Eigen::AngleAxisd(spec.tilt_rad * std::cos(0.9 * f), Eigen::Vector3d::UnitY()))
                 .toRotationMatrix();
    }
    const Eigen::Matrix3d R = turn * down;
    const Rigid3d rig_from_world(Eigen::Quaterniond(R), -(R * centre));
    scene.rig_from_world[frame_id] = rig_from_world;
    SfmFrame frame{frame_id, spec.stereo ? RigId(1) : RigId(), {}};
    for (int s = 0; s < (spec.stereo ? 2 : 1); ++s) {
      const ImageId image_id(next_image++);
      const Rigid3d cam = s == 0 ? rig_from_world : right_from_left * rig_from_world;
      const Camera& camera = in.cameras.at(CameraId(s + 1));
      SfmImage image{image_id, camera.camera_id, frame_id,
                     (s == 0 ? "left/" : "right/") + std::to_string(f) + ".png", {}, {}};
      for (int p = 0; p < static_cast<int>(scene.points.size()); ++p) {
        const Eigen::Vector3d x = cam * scene.points[p];
        if (x.z() <= 0.1) continue;
        const Eigen::Vector2d uv = ImageFromCamera(camera, x);
        if (uv.x() < 0 || uv.y() < 0 || uv.x() > camera.width || uv.y() > camera.height) continue;
        keypoint_of[image_id][p] = static_cast<std::uint32_t>(image.keypoints.size());
        image.keypoints.push_back(uv);
      }
      in.images[image_id] = image;
      frame.sensors.push_back({image_id, s == 0 ? Rigid3d() : right_from_left});
    }
    if (spec.stereo) {
      in.frames[frame_id] = frame;
    } else {
      const ImageId id = frame.sensors[0].image_id;
      in.images[id].frame_id = FrameId(id.value);
      in.frames[FrameId(id.value)] = SfmFrame{FrameId(id.value), RigId(), {{id, Rigid3d()}}};
      scene.rig_from_world[FrameId(id.value)] = rig_from_world;
    }
  }
  const auto add_pair = [&](ImageId a, ImageId b) {
    SfmPair pair{a, b, {}, std::nullopt};
    for (const auto& [p, k] : keypoint_of[a]) {
      const auto other = keypoint_of[b].find(p);
      if (other != keypoint_of[b].end()) pair.matches.emplace_back(k, other->second);
    }
    const Rigid3d a_pose = in.stereo ? scene.rig_from_world.at(in.images.at(a).frame_id)
                                     : scene.rig_from_world.at(FrameId(a.value));
    const Rigid3d b_pose = in.stereo ? scene.rig_from_world.at(in.images.at(b).frame_id)
                                     : scene.rig_from_world.at(FrameId(b.value));
    pair.b_from_a = b_pose * a_pose.Inverse();
    if (!spec.relative_poses) pair.b_from_a.reset();
    if (pair.matches.size() >= 15) in.pairs.push_back(pair);
  };
  const int per_frame = spec.stereo ? 2 : 1;
  for (int f = 0; f < spec.frames; ++f) {
    const ImageId left(1 + per_frame * f);
    if (spec.stereo) add_pair(left, ImageId(left.value + 1));
    for (int g = f + 1; g < spec.frames && g <= f + spec.across; ++g) {
      bool gap = false;
      for (const int after : spec.gap_after) gap = gap || (f <= after && g > after);
      if (!gap) add_pair(left, ImageId(1 + per_frame * g));
    }
  }
  return scene;
}

}  // namespace benthic::testing
