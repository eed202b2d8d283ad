#include "benthic/matching/rectified_keypoints.h"

#include <cmath>

#include "benthic/matching/two_view.h"

namespace benthic {
namespace {

// Scale and orientation from COLMAP's keypoint columns.
void SetShape(const float* row, int cols, RectifiedPoint& p) {
  if (cols == 4) {
    p.scale = row[2];
    p.angle = row[3];
  } else if (cols >= 6) {
    p.scale = std::hypot(row[2], row[4]);
    p.angle = std::atan2(row[4], row[2]);
  }
}

template <typename Rectify>
std::vector<RectifiedPoint> RectifyKeypoints(const Keypoints& k, Rectify rectify) {
  std::vector<RectifiedPoint> out(k.rows);
  for (int i = 0; i < k.rows; ++i) {
    const float* row = &k.data[std::size_t(i) * k.cols];
    out[i] = rectify(Eigen::Vector2d(row[0], row[1]));
    SetShape(row, k.cols, out[i]);
  }
  return out;
}

}  // namespace

std::vector<RectifiedPoint> RectifyLeftKeypoints(const StereoGeometry& g, const Keypoints& k) {
  return RectifyKeypoints(k, [&](const Eigen::Vector2d& p) { return g.RectifyLeft(p); });
}

std::vector<RectifiedPoint> RectifyRightKeypoints(const StereoGeometry& g, const Keypoints& k) {
  return RectifyKeypoints(k, [&](const Eigen::Vector2d& p) { return g.RectifyRight(p); });
}

TwoViewGeometryRow StereoPairGeometry(const StereoGeometry& g, const FeatureMatches& inliers) {
  const StereoRig& rig = g.Rig();
  return CalibratedGeometry(rig.left, rig.right, rig.right_from_left.rotation.toRotationMatrix(),
                            rig.right_from_left.translation, inliers);
}

}  // namespace benthic
