#pragma once
// What the dense stage works on: the project's sparse model as undistorted (PINHOLE) views, each
// with the image it is read from, its rig partner, the sparse points it sees, and its neighbours.
//
// The cameras are the model's (sparse/cameras.txt, refined by benthic-sfm where the user asked),
// never the raw calibration: the depth maps carry no error the model had removed. An image's
// undistorted camera keeps its focal lengths, principal point and size and drops the distortion
// (PinholeOf); its pose is the model's.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/camera.h"
#include "benthic/camera/rigid3d.h"
#include "benthic/core/ids.h"
#include "benthic/core/project.h"
#include "benthic/model/reconstruction.h"

namespace benthic {

struct DenseView {
  ImageId image_id;
  std::string name;       // the model's (and the workspace's) image name
  Camera source_camera;   // the model's camera, with its distortion
  Camera camera;          // PINHOLE: the undistorted image's
  Rigid3d cam_from_world;
  std::string source_path;  // the colour-corrected copy where there is one, else the original
  int partner = -1;         // the rig partner's index in DenseInput::views (-1: none)
  bool left = true;         // the frame's reference image (a mono view is its own)
  std::vector<Eigen::Vector3d> points;  // the sparse points it sees (world)
};

struct DenseInput {
  std::string sparse_dir;
  Reconstruction model;         // as read from sparse/
  std::vector<DenseView> views;  // every registered image, in the model's image order
};

// Which file a view is read from: the colour-corrected copy where the project has one (what the
// dense stage matches), or always the original (what a physical model of the water inverts).
enum class ViewImages { kCorrectedWhereThere, kOriginal };

// Reads <project>/sparse/ and maps its images onto the project. BadInput naming what is wrong:
// no sparse model, a model image that is not in the project's database, whose file is missing or
// unreadable, or whose size is not its camera's (each image's header is read).
DenseInput ReadDenseInput(const Project& project,
                          ViewImages images = ViewImages::kCorrectedWhereThere);

// A digest of what the views are made from: the sparse model's files and each view's image
// (its name, and the path, size and modification time of the file it is read from).
std::string DenseInputDigest(const DenseInput& input);

// The camera without its distortion.
Camera PinholeOf(const Camera& camera);

// The model with every camera PINHOLE (PinholeOf) and its 2D points moved to the undistorted
// images: what the workspace's sparse/ holds.
Reconstruction UndistortedModel(const Reconstruction& model);

// The depths (along the view's optical axis) of the sparse points in front of it, sorted.
std::vector<double> SparseDepths(const DenseView& view);

struct DepthRange {
  double min = 0, max = 0;
  bool from_points = false;  // false: the survey's range (the view sees too few points)
};
// The view's depth range: its sparse points' 2nd and 98th percentile depths widened by `margin`
// (0.2: 20 % nearer and farther); with fewer than 10 points, `fallback`.
DepthRange ViewDepthRange(const DenseView& view, double margin, const DepthRange& fallback);
// Every view's points together: the fallback for views that see too few.
DepthRange SurveyDepthRange(const DenseInput& input, double margin);

// Up to `count` other views for `view`, best first, scored by the sparse points they share
// weighted by the triangulation angle (an angle below `min_angle_deg` counts little, as does a
// near-zero baseline), and the rig partner first. Views sharing no point are left out.
std::vector<int> SelectNeighbours(const DenseInput& input, int view, int count,
                                  double min_angle_deg);

}  // namespace benthic
