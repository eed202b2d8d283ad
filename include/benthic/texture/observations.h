#pragma once
// Which views see each face, and what each sees of it (step 2 of texture.h).
//
// A view sees a face when
//   - its three corners project into the image (camera/field_of_view.h) in front of it;
//   - the camera is at most `max_view_angle` from the face's normal, on either side (a mesh
//     oriented inwards is textured all the same; the ray test hides a closed surface's far side);
//   - nothing of the mesh lies between: the ray from the camera centre to the face's centroid,
//     cut 1e-4 of its length short, meets no triangle (geometry/ray_caster.h); a face larger
//     than 4 pixels in the image is also tested at its three corners pulled a fifth of the way
//     to the centroid, so that a face half hidden at an occluding edge is not taken.
// For each such view the face's projection is sampled (one sample for a face under 4 pixels,
// else k x k barycentric sub-triangle centres, k = ceil(sqrt(area) / 2) up to 8): the mean
// linear colour (value^gamma), the mean gradient magnitude of the grey image (central
// differences), and the projected area in pixels. The view's quality for the face is
// area x (mean gradient + 0.002) ("gmi", after Waechter et al.'s data term) or the area alone.
// Each face keeps its `max_views` best views; `fit_faces` faces spread over the mesh keep every
// view, for the water fit.
#include <vector>

#include <Eigen/Core>

#include "benthic/camera/field_of_view.h"
#include "benthic/core/progress.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/texture/face_graph.h"
#include "benthic/texture/texture_input.h"

namespace benthic {

// A view's pose as the steps use it.
struct ViewFrame {
  FieldOfView field;           // references the view's camera
  Eigen::Matrix3d rotation;    // cam_from_world
  Eigen::Vector3d translation;
  Eigen::Vector3d centre;      // in the world

  explicit ViewFrame(const DenseView& view);
  Eigen::Vector3d InCamera(const Eigen::Vector3d& world) const { return rotation * world + translation; }
};

struct FaceObservation {
  int view = -1;
  float quality = 0;          // the data term's score (larger is better)
  float area_px = 0;          // the projected area, pixels
  float range = 0;            // camera centre to the centroid, metres
  float cos_incidence = 0;    // the face normal . the unit direction to the camera
  float cos_axis = 0;         // the centroid's ray . the optical axis
  Eigen::Vector2f pixel{0, 0};                    // the centroid's projection (COLMAP)
  Eigen::Vector3f colour = Eigen::Vector3f::Zero();  // mean linear RGB over the projection
};

struct ObservationOptions {
  std::string data_term = "gmi";  // gmi or area
  double max_view_angle_deg = 75;
  int max_views = 10;
  int fit_faces = 20000;
  double gamma = 2.2;
};

struct FaceObservations {
  std::vector<std::vector<FaceObservation>> faces;  // per face, best quality first
  std::vector<int> fit_faces;                       // faces that kept every view, ascending
  std::size_t visible_pairs = 0;                    // (face, view) pairs seen, before the cap
};

FaceObservations ObserveFaces(const TriangleMesh& mesh, const FaceGeometry& geometry,
                              const std::vector<DenseView>& views, const ViewImageLoader& load,
                              const ObservationOptions& options, ProgressSink& progress);

}  // namespace benthic
