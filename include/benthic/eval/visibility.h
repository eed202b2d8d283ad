#pragma once
// Which points of the ground-truth surface a survey's cameras saw (benthic-eval --gt-visible).
// A camera sees a point p when
//   - p lies in front of it: z > 0 in camera coordinates (x, y, z) = cam_from_world * p;
//   - p projects inside its image: ImageFromCamera (the camera's OpenCV distortion) gives a
//     pixel in [0, width] x [0, height] (COLMAP's convention), and the normalised radius
//     |(x, y)| / z is at most that of the image border's rays (times 1.005), so that the
//     distortion polynomial, which folds back far outside the field of view, cannot bring in a
//     point beyond the image's edge;
//   - nothing of the surface lies between: the segment from the camera centre towards p, of
//     length (1 - tolerance) |p - centre|, meets no triangle (geometry/ray_caster.h, Embree).
// A point is kept when at least `min_cameras` cameras see it. Points are judged in parallel
// (oneTBB); each stops at its `min_cameras`-th camera.
#include <map>
#include <vector>

#include "benthic/camera/rig.h"
#include "benthic/eval/surface.h"
#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct SurveyCamera {
  Camera camera;
  Rigid3d cam_from_world;
};

// The left and right cameras of every frame: rig_from_world (the rig frame is the left camera)
// and right_from_left * rig_from_world, with the rig's intrinsics.
std::vector<SurveyCamera> StereoSurveyCameras(const std::map<int, Rigid3d>& rig_from_world,
                                              const StereoRig& rig);

struct VisibilityOptions {
  int min_cameras = 2;                // cameras that must see a point for it to be kept
  double occlusion_tolerance = 1e-4;  // relative to the distance: a surface this close in
                                      // front of the point does not hide it
};

// For each of `points` (on `surface`), whether at least options.min_cameras of `cameras` see
// it.
std::vector<bool> SeenByCameras(const TriangleMesh& surface,
                                const std::vector<SurveyCamera>& cameras,
                                const std::vector<Eigen::Vector3d>& points,
                                const VisibilityOptions& options = {},
                                const QueryProgress& progress = {});

}  // namespace benthic
