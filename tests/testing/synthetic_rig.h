#pragma once
// A calibrated stereo rig with distortion and a cloud of points in front of it, and keypoint
// and descriptor tables, for the camera and matching tests' exact answers.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "benthic/camera/rig.h"
#include "benthic/core/database.h"

namespace benthic::testing {

inline Camera TestCamera(double f, double k1) {
  Camera c;
  c.model = CameraModel::kOpenCv;
  c.width = 640;
  c.height = 480;
  c.params = {f, f * 1.001, 320.5, 240.5, k1, 0.01, 0.0005, -0.0003};
  return c;
}

// Baseline 0.12 m to the right (T = -R c), a small rotation between the cameras.
inline StereoRig TestRig(bool vertical = false) {
  StereoRig rig;
  rig.left = TestCamera(600, -0.05);
  rig.right = TestCamera(610, -0.04);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
  const Eigen::Vector3d centre = vertical ? Eigen::Vector3d(0.003, 0.12, 0.002)
                                          : Eigen::Vector3d(0.12, 0.003, -0.002);
  rig.right_from_left = Rigid3d(q, -(q * centre));
  return rig;
}

// Points (left camera coordinates) seen by both cameras, depths in [z0, z1].
inline std::vector<Eigen::Vector3d> PointsInView(const StereoRig& rig, int n, double z0, double z1,
                                                 unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < n) {
    const double z = z0 + (z1 - z0) * u(rng);
    const Eigen::Vector3d p((u(rng) - 0.5) * 0.8 * z, (u(rng) - 0.5) * 0.6 * z, z);
    const Eigen::Vector3d r = rig.right_from_left * p;
    const Eigen::Vector2d a = ImageFromCamera(rig.left, p), b = ImageFromCamera(rig.right, r);
    if (a.x() > 1 && a.x() < 639 && a.y() > 1 && a.y() < 479 && b.x() > 1 && b.x() < 639 &&
        b.y() > 1 && b.y() < 479) {
      points.push_back(p);
    }
  }
  return points;
}

inline void AppendKeypoint(Keypoints& k, const Eigen::Vector2d& p) {
  k.cols = 6;
  for (const float v : {float(p.x()), float(p.y()), 1.0f, 0.0f, 0.0f, 1.0f}) k.data.push_back(v);
  ++k.rows;
}

// A random descriptor of unit length x 512, as benthic-features stores.
inline std::vector<std::uint8_t> RandomDescriptor(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> v(128);
  double norm = 0;
  for (auto& x : v) {
    x = u(rng) * u(rng);
    norm += x * x;
  }
  std::vector<std::uint8_t> out(128);
  for (int i = 0; i < 128; ++i) out[i] = static_cast<std::uint8_t>(std::min(255.0, 512 * v[i] / std::sqrt(norm)));
  return out;
}

inline std::vector<std::uint8_t> Perturbed(const std::vector<std::uint8_t>& d, std::mt19937& rng, int amplitude) {
  std::uniform_int_distribution<int> u(-amplitude, amplitude);
  std::vector<std::uint8_t> out(d);
  for (auto& x : out) x = static_cast<std::uint8_t>(std::clamp(int(x) + u(rng), 0, 255));
  return out;
}

inline void AppendDescriptor(Descriptors& d, const std::vector<std::uint8_t>& bytes) {
  d.cols = 128;
  d.data.insert(d.data.end(), bytes.begin(), bytes.end());
  ++d.rows;
}

}  // namespace benthic::testing
