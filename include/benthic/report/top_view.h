#pragma once
// "Seen from above" for the report's pictures: an orthographic view along a direction, and
// the fit of what it shows into a picture of a given size.
//
// A TopView is an orthonormal frame: `forward` the viewing direction, `right` and `down` the
// picture's x and y axes (down = forward x right, as a camera's x, y, z). A point p shows at
// screen (right . p, down . p), at depth forward . p. The report's view is the registered
// cameras' (TopViewOfCameras): the seafloor as the survey's cameras saw it. Without cameras
// the default looks down -z with x to the right and y up (benthic-synth's world).
#include <Eigen/Core>
#include <vector>

#include "benthic/camera/rigid3d.h"

namespace benthic {

struct TopView {
  Eigen::Vector3d right{1, 0, 0};
  Eigen::Vector3d down{0, -1, 0};
  Eigen::Vector3d forward{0, 0, -1};

  Eigen::Vector2d Screen(const Eigen::Vector3d& p) const { return {right.dot(p), down.dot(p)}; }
  double Depth(const Eigen::Vector3d& p) const { return forward.dot(p); }
  // The point at screen (a, b) and depth d.
  Eigen::Vector3d Point(const Eigen::Vector2d& s, double depth) const {
    return s.x() * right + s.y() * down + depth * forward;
  }
};

// forward: the mean of the cameras' optical axes (their +z in the world); right: the mean of
// their +x axes, made orthogonal to forward. The default view when there are none (or the axes
// cancel out).
TopView TopViewOfCameras(const std::vector<Rigid3d>& cams_from_world);

// Screen coordinates fitted into a picture: the bounds' longer side spans `long_side` - 2
// `margin` pixels, the shorter one keeps the aspect ratio.
//   pixel = margin + (screen - min) * scale,  scale = (long_side - 2 margin) / longer extent
//   width = 2 margin + extent.x * scale, height = 2 margin + extent.y * scale (rounded up)
// Bounds of zero extent (one point) get scale 1.
struct ScreenFit {
  Eigen::Vector2d min{0, 0};
  double scale = 1;
  double margin = 0;
  int width = 0, height = 0;

  Eigen::Vector2d Pixel(const Eigen::Vector2d& screen) const {
    return (screen - min) * scale + Eigen::Vector2d(margin, margin);
  }
  Eigen::Vector2d ScreenOf(const Eigen::Vector2d& pixel) const {
    return (pixel - Eigen::Vector2d(margin, margin)) / scale + min;
  }
};
ScreenFit FitScreen(const Eigen::Vector2d& min, const Eigen::Vector2d& max, int long_side,
                    double margin);

}  // namespace benthic
