#include "benthic/matching/two_view.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <Eigen/Geometry>

namespace benthic {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& t) {
  Eigen::Matrix3d m;
  m << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return m;
}

// The pinhole part of a camera in COLMAP's pixel convention.
Eigen::Matrix3d PinholeMatrix(const Camera& c) {
  Eigen::Matrix3d K;
  K << c.Fx(), 0, c.Cx(), 0, c.Fy(), c.Cy(), 0, 0, 1;
  return K;
}

std::array<double, 9> RowMajor(const Eigen::Matrix3d& m) {
  std::array<double, 9> out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
  return out;
}

}  // namespace

TwoViewGeometryRow CalibratedGeometry(const Camera& camera_a, const Camera& camera_b,
                                      const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                      FeatureMatches inliers) {
  const Eigen::Matrix3d E = Skew(t) * R;
  const Eigen::Matrix3d F =
      PinholeMatrix(camera_b).inverse().transpose() * E * PinholeMatrix(camera_a).inverse();
  TwoViewGeometryRow g;
  g.config = TwoViewConfig::kCalibrated;
  g.inliers = std::move(inliers);
  g.E = RowMajor(E);
  g.F = RowMajor(F / F.norm());
  const Eigen::Quaterniond q(R);
  g.qvec = {q.w(), q.x(), q.y(), q.z()};
  g.tvec = {t.x(), t.y(), t.z()};
  return g;
}

std::vector<Eigen::Vector2d> KeypointRays(const Camera& camera, const Keypoints& k) {
  std::vector<Eigen::Vector2d> rays(k.rows);
  for (int i = 0; i < k.rows; ++i) {
    rays[i] = CameraRayFromImage(camera, {k.data[i * k.cols], k.data[i * k.cols + 1]}).head<2>();
  }
  return rays;
}

TwoViewGeometryRow VerifyCalibrated(const Camera& camera_a, const std::vector<Eigen::Vector2d>& rays_a,
                                    const Camera& camera_b, const std::vector<Eigen::Vector2d>& rays_b,
                                    const FeatureMatches& matches, const VerifyOptions& o) {
  TwoViewGeometryRow g;
  g.config = TwoViewConfig::kDegenerate;
  if (static_cast<int>(matches.size()) < std::max(o.min_inliers, 5)) return g;
  const double f = 0.25 * (camera_a.Fx() + camera_a.Fy() + camera_b.Fx() + camera_b.Fy());
  const double cx = 0.5 * (camera_a.Cx() + camera_b.Cx());
  const double cy = 0.5 * (camera_a.Cy() + camera_b.Cy());
  std::vector<cv::Point2d> pa, pb;
  pa.reserve(matches.size());
  pb.reserve(matches.size());
  for (const auto& [i, j] : matches) {
    pa.emplace_back(f * rays_a[i].x() + cx, f * rays_a[i].y() + cy);
    pb.emplace_back(f * rays_b[j].x() + cx, f * rays_b[j].y() + cy);
  }
  const cv::Matx33d K(f, 0, cx, 0, f, cy, 0, 0, 1);
  cv::Mat mask, E, R, t;
  try {
    E = cv::findEssentialMat(pa, pb, K, cv::USAC_ACCURATE, o.confidence, o.max_error_px,
                             o.max_iterations, mask);
    if (E.rows != 3 || E.cols != 3 || cv::countNonZero(mask) < o.min_inliers) return g;
    cv::recoverPose(E, pa, pb, K, R, t, mask);
  } catch (const cv::Exception&) {
    return g;  // a configuration OpenCV cannot solve (e.g. every point on a line): unverified
  }
  FeatureMatches inliers;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    if (mask.at<unsigned char>(static_cast<int>(k)) != 0) inliers.push_back(matches[k]);
  }
  if (static_cast<int>(inliers.size()) < o.min_inliers) return g;
  // recoverPose's R, t with |t| = 1 give USAC's E again (up to scale): [t]x R.
  Eigen::Matrix3d r;
  Eigen::Vector3d tv;
  cv::cv2eigen(R, r);
  cv::cv2eigen(t, tv);
  return CalibratedGeometry(camera_a, camera_b, r, tv.normalized(), std::move(inliers));
}

}  // namespace benthic
