#pragma once
// What a camera sees: whether a point in camera coordinates projects into its image. The test
// every stage that asks "does this camera see that point" shares (benthic-eval --gt-visible,
// texturing):
//   - the point lies in front: z > 0;
//   - its normalised radius |(x, y)| / z is at most that of the widest ray through the image's
//     border (65 rays per side, through CameraRayFromImage) times 1.005: OpenCV's distortion
//     polynomial folds points far outside the field of view back into the image, and this keeps
//     them out;
//   - ImageFromCamera gives a pixel in [0, width] x [0, height] (COLMAP's convention).
#include <Eigen/Core>

#include "benthic/camera/camera.h"

namespace benthic {

class FieldOfView {
 public:
  // The camera is referenced, not copied: it must outlive the field of view.
  explicit FieldOfView(const Camera& camera);

  // True when the point (camera coordinates) is seen; then `pixel` (when given) holds its
  // projection.
  bool Contains(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel = nullptr) const;

  const Camera& camera() const { return *camera_; }

 private:
  const Camera* camera_;
  double max_radius2_;  // the widest normalised radius inside the image, squared, with the margin
};

}  // namespace benthic
