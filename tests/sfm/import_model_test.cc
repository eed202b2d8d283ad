// Importing a COLMAP model into a stereo project: image ids remapped by name, tracks rewritten,
// cameras with the project's ids and the model's parameters, frames and rigs from the project,
// the model's scale against the calibrated baseline; and what cannot be imported.
#include "benthic/sfm/import_model.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>

#include "benthic/camera/rig.h"
#include "benthic/model/colmap_model.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

constexpr int kNumFrames = 4;
constexpr int kPointsPerImage = 5;
constexpr double kModelScale = 0.4;  // model units per metre

Camera TestCamera(double f, double cx) {
  const Eigen::Matrix3d K = (Eigen::Matrix3d() << f, 0, cx, 0, f + 1, 479.5, 0, 0, 1).finished();
  return CameraFromOpenCv(K, {-0.1, 0.02, 0, 0}, 1280, 960);
}

std::string FrameName(int frame) {
  char name[16];
  std::snprintf(name, sizeof name, "%02d", frame);
  return name;
}
std::string Name(bool left, int frame) {
  return std::string(left ? "left/" : "right/") + FrameName(frame) + ".png";
}

// A stereo project with kNumFrames frames: images left/00.png, right/00.png, left/01.png, ...
// (ids 1, 2, 3, ... in that order), every image with kPointsPerImage keypoints.
class StereoProject {
 public:
  StereoProject() : db_(Database::Create(dir_ / "database.db")) {
    left_camera_ = db_.AddCamera(ToCameraRow(TestCamera(1000, 639.5)));
    right_camera_ = db_.AddCamera(ToCameraRow(TestCamera(1010, 641)));
    right_from_left_ = {
        Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1, 0.1).normalized())),
        Eigen::Vector3d(-0.12, 0.004, -0.002)};
    rig_ = db_.AddRig({RigId(), "rig", right_from_left_.translation.norm()});
    db_.AddRigCamera(ToRigCameraRow(rig_, left_camera_, "left", Rigid3d()));
    db_.AddRigCamera(ToRigCameraRow(rig_, right_camera_, "right", right_from_left_));
    for (int f = 0; f < kNumFrames; ++f) {
      const ImageId left = AddImage(Name(true, f), left_camera_);
      const ImageId right = AddImage(Name(false, f), right_camera_);
      frames_.push_back(db_.AddFrame({FrameId(), FrameName(f), {}, rig_, left, right}));
    }
  }

  const Database& Db() const { return db_; }
  Database& Db() { return db_; }
  std::string Path(const std::string& name) const { return dir_ / name; }
  ImageId Id(const std::string& name) const { return ids_.at(name); }
  CameraId LeftCamera() const { return left_camera_; }
  CameraId RightCamera() const { return right_camera_; }
  RigId Rig() const { return rig_; }
  const Rigid3d& RightFromLeft() const { return right_from_left_; }
  FrameId Frame(int f) const { return frames_[f]; }

 private:
  ImageId AddImage(const std::string& name, CameraId camera) {
    const ImageId id = db_.AddImage({ImageId(), name, camera});
    Keypoints keypoints;
    keypoints.rows = kPointsPerImage;
    keypoints.cols = 2;
    keypoints.data.assign(2 * kPointsPerImage, 10.f);
    db_.WriteKeypoints(id, keypoints);
    ids_[name] = id;
    return id;
  }

  ScratchDir dir_;
  Database db_;
  CameraId left_camera_, right_camera_;
  RigId rig_;
  Rigid3d right_from_left_;
  std::map<std::string, ImageId> ids_;
  std::vector<FrameId> frames_;
};

// What COLMAP might have made of the project: its own ids in another order (camera 7 left,
// camera 2 right; images numbered backwards), its own intrinsics, poses in its own scale, the
// right image of the last frame not registered, and one image with more 2D points.
Reconstruction ColmapModel(const StereoProject& project) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Reconstruction model;
  model.cameras[CameraId(7)] = TestCamera(1003.5, 640.25);
  model.cameras[CameraId(7)].camera_id = CameraId(7);
  model.cameras[CameraId(2)] = TestCamera(1012.25, 640.75);
  model.cameras[CameraId(2)].camera_id = CameraId(2);
  const Rigid3d scaled_right_from_left{project.RightFromLeft().rotation,
                                       kModelScale * project.RightFromLeft().translation};
  std::int64_t next_id = 20;
  for (int f = 0; f < kNumFrames; ++f) {
    const Rigid3d left_from_world{
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized(),
        Eigen::Vector3d(normal(rng), normal(rng), normal(rng))};
    for (const bool left : {true, false}) {
      if (f == kNumFrames - 1 && !left) continue;
      ModelImage image{ImageId(next_id--),
                       CameraId(left ? 7 : 2),
                       Name(left, f),
                       left ? left_from_world : scaled_right_from_left * left_from_world,
                       {},
                       {}};
      const int num_points = kPointsPerImage + (f == 1 && left ? 1 : 0);
      image.points2d.assign(num_points, Eigen::Vector2d(10.5, 20.5));
      image.point3d_ids.assign(num_points, Point3DId());
      model.images[image.image_id] = image;
    }
  }
  // Point k is 2D point k of every image whose id has the parity of k.
  for (int k = 0; k < kPointsPerImage; ++k) {
    Point3D& point = model.points[Point3DId(k + 1)];
    for (auto& [id, image] : model.images) {
      if (id.value % 2 != k % 2) continue;
      point.track.push_back({id, static_cast<std::uint32_t>(k)});
      image.point3d_ids[k] = Point3DId(k + 1);
    }
  }
  return model;
}

// The track of every point as (image name, 2D point index).
std::map<Point3DId, std::set<std::pair<std::string, std::uint32_t>>> NamedTracks(
    const Reconstruction& model) {
  std::map<Point3DId, std::set<std::pair<std::string, std::uint32_t>>> tracks;
  for (const auto& [id, point] : model.points) {
    for (const TrackElement& element : point.track) {
      tracks[id].emplace(model.images.at(element.image_id).name, element.point2d_idx);
    }
  }
  return tracks;
}

// spdlog's messages while it lives.
class CapturedLog {
 public:
  CapturedLog() : sink_(std::make_shared<spdlog::sinks::ostream_sink_mt>(text_)) {
    spdlog::default_logger()->sinks().push_back(sink_);
  }
  ~CapturedLog() {
    auto& sinks = spdlog::default_logger()->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  }
  std::string Text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_;
};

TEST(ImportColmapModel, MapsTheModelOntoTheProject) {
  StereoProject project;
  const Reconstruction colmap = ColmapModel(project);
  WriteColmapTextModel(project.Path("colmap"), colmap);
  ImportSummary summary;
  CapturedLog log;
  const Reconstruction model = ImportColmapModel(project.Db(), project.Path("colmap"), &summary);

  // Images: the project's ids, names and cameras; the model's poses and 2D points.
  ASSERT_EQ(model.images.size(), colmap.images.size());
  for (const auto& [colmap_id, colmap_image] : colmap.images) {
    const ImageId id = project.Id(colmap_image.name);
    const ModelImage& image = model.images.at(id);
    EXPECT_EQ(image.image_id, id);
    EXPECT_EQ(image.name, colmap_image.name);
    const bool left = colmap_image.name.rfind("left/", 0) == 0;
    EXPECT_EQ(image.camera_id, left ? project.LeftCamera() : project.RightCamera());
    EXPECT_EQ(image.cam_from_world.translation, colmap_image.cam_from_world.translation);
    EXPECT_EQ(image.points2d, colmap_image.points2d);
  }
  // Cameras: the project's ids with the model's parameters.
  ASSERT_EQ(model.cameras.size(), 2u);
  EXPECT_EQ(model.cameras.at(project.LeftCamera()).params, colmap.cameras.at(CameraId(7)).params);
  EXPECT_EQ(model.cameras.at(project.LeftCamera()).camera_id, project.LeftCamera());
  EXPECT_EQ(model.cameras.at(project.RightCamera()).params, colmap.cameras.at(CameraId(2)).params);
  // Tracks: the same observations, by the project's ids, consistent with point3d_ids.
  EXPECT_EQ(NamedTracks(model), NamedTracks(colmap));
  for (const auto& [id, point] : model.points) {
    for (const TrackElement& element : point.track) {
      EXPECT_EQ(model.images.at(element.image_id).point3d_ids.at(element.point2d_idx), id);
    }
  }
  // Frames: the three with both images, posed by their left image, on the project's rig.
  ASSERT_EQ(model.frames.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    const ModelFrame& frame = model.frames.at(project.Frame(f));
    EXPECT_EQ(frame.rig_id, project.Rig());
    EXPECT_EQ(frame.left_image_id, project.Id(Name(true, f)));
    EXPECT_EQ(frame.right_image_id, project.Id(Name(false, f)));
    const Rigid3d& left_pose = model.images.at(frame.left_image_id).cam_from_world;
    EXPECT_EQ(frame.rig_from_world.rotation.coeffs(), left_pose.rotation.coeffs());
    EXPECT_EQ(frame.rig_from_world.translation, left_pose.translation);
  }
  ASSERT_EQ(model.rigs.size(), 1u);
  const ModelRig& rig = model.rigs.at(project.Rig());
  EXPECT_EQ(rig.left_camera_id, project.LeftCamera());
  EXPECT_EQ(rig.right_camera_id, project.RightCamera());
  EXPECT_LT((rig.right_from_left.translation - project.RightFromLeft().translation).norm(), 1e-15);
  EXPECT_LT(rig.right_from_left.rotation.angularDistance(project.RightFromLeft().rotation), 1e-12);
  // The summary: the model's scale against the calibration, the image with other 2D points.
  const double baseline = project.RightFromLeft().translation.norm();
  EXPECT_EQ(summary.num_images, 7u);
  EXPECT_EQ(summary.num_frames, 3u);
  EXPECT_NEAR(summary.mean_frame_baseline, kModelScale * baseline, 1e-12);
  EXPECT_NEAR(summary.mean_calibrated_baseline_m, baseline, 1e-15);
  EXPECT_EQ(MeanFrameBaseline(model), summary.mean_frame_baseline);
  EXPECT_EQ(summary.num_keypoint_mismatches, 1u);
  EXPECT_CONTAINS(log.Text(), "left/01.png: 6 2D points, 5 keypoints");
  EXPECT_CONTAINS(log.Text(), "not the project's keypoints");
}

TEST(ImportColmapModel, FramesFollowTheRigOnlyOnceScaled) {
  StereoProject project;
  WriteColmapTextModel(project.Path("colmap"), ColmapModel(project));
  const Reconstruction model = ImportColmapModel(project.Db(), project.Path("colmap"));
  // COLMAP posed the right images on their own and in its own scale: the frames are written,
  // but rig.txt's check refuses them until the model is scaled and refined with the rig.
  WriteColmapTextModel(project.Path("stereo"), model);
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(project.Path("stereo")); }),
                  "the right image's cam_from_world differs from right_from_left * rig_from_world");
  Reconstruction mono = model;
  mono.frames.clear();
  mono.rigs.clear();
  WriteColmapTextModel(project.Path("mono"), mono);
  EXPECT_EQ(ReadColmapModel(project.Path("mono")).images.size(), model.images.size());
}

TEST(ImportColmapModel, ImagesNotInTheProject) {
  StereoProject project;
  Reconstruction colmap = ColmapModel(project);
  for (int i = 0; i < 7; ++i) {
    const ImageId id(100 + i);
    colmap.images[id] = {id, CameraId(7), "other/" + std::to_string(i) + ".png", {}, {}, {}};
  }
  WriteColmapTextModel(project.Path("colmap"), colmap);
  const std::string message =
      BadInputMessage([&] { ImportColmapModel(project.Db(), project.Path("colmap")); });
  EXPECT_CONTAINS(message, project.Path("colmap"));
  EXPECT_CONTAINS(message, "7 of the model's 14 images are not in the project");
  EXPECT_CONTAINS(message,
                  "other/0.png, other/1.png, other/2.png, other/3.png, other/4.png and "
                  "2 more");
}

TEST(ImportColmapModel, OneModelCameraPerProjectCamera) {
  StereoProject project;
  Reconstruction colmap = ColmapModel(project);
  colmap.images.begin()->second.camera_id = CameraId(2);  // left/03.png on the right camera
  WriteColmapTextModel(project.Path("shared"), colmap);
  EXPECT_CONTAINS(BadInputMessage([&] { ImportColmapModel(project.Db(), project.Path("shared")); }),
                  "model camera 2 holds images of two project cameras: left/03.png (project "
                  "camera 1) and right/02.png (project camera 2)");

  colmap = ColmapModel(project);
  colmap.cameras[CameraId(9)] = colmap.cameras.at(CameraId(7));
  colmap.cameras[CameraId(9)].camera_id = CameraId(9);
  colmap.images.rbegin()->second.camera_id = CameraId(9);  // left/00.png on its own camera
  WriteColmapTextModel(project.Path("split"), colmap);
  EXPECT_CONTAINS(BadInputMessage([&] { ImportColmapModel(project.Db(), project.Path("split")); }),
                  "model cameras 7 and 9");

  colmap = ColmapModel(project);
  colmap.cameras.at(CameraId(2)).width = 640;
  WriteColmapTextModel(project.Path("resized"), colmap);
  EXPECT_CONTAINS(
      BadInputMessage([&] { ImportColmapModel(project.Db(), project.Path("resized")); }),
      "model camera 2 is 640 x 960 pixels, but its images' project camera 2 is 1280 x 960");
}

}  // namespace
}  // namespace benthic
