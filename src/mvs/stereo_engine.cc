#include "benthic/mvs/stereo_engine.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "benthic/camera/stereo_geometry.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/mvs/depth_normals.h"

namespace benthic {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// The rectified pixel grid that holds the undistorted left image: grid pixel (i, j) is at
// rectified row row0 + i and column col0 + j (both images use the same grid).
struct Grid {
  double row0 = 0, col0 = 0;
  int rows = 0, cols = 0;
};

Grid RectifiedGrid(const StereoGeometry& g, const Camera& pinhole) {
  double r0 = 1e300, r1 = -1e300, c0 = 1e300, c1 = -1e300;
  auto add = [&](double x, double y) {
    const RectifiedPoint p = g.RectifyLeftRay(CameraRayFromImage(pinhole, {x, y}));
    r0 = std::min<double>(r0, p.row), r1 = std::max<double>(r1, p.row);
    c0 = std::min<double>(c0, p.column), c1 = std::max<double>(c1, p.column);
  };
  const int w = pinhole.width, h = pinhole.height;
  for (int x = 0; x <= w; x += 8) add(std::min(x, w), 0), add(std::min(x, w), h);
  for (int y = 0; y <= h; y += 8) add(0, std::min(y, h)), add(w, std::min(y, h));
  add(w, h);
  Grid grid;
  grid.row0 = std::floor(r0);
  grid.col0 = std::floor(c0);
  grid.rows = static_cast<int>(std::ceil(r1) - grid.row0) + 1;
  grid.cols = static_cast<int>(std::ceil(c1) - grid.col0) + 1;
  return grid;
}

// One image resampled onto the grid (grey, float), straight from the distorted original, by
// cubic interpolation (linear smooths by an amount that depends on the sub-pixel position, which
// biases the disparities: on an exact plane, 0.15 % of the depth against 0.055 %).
// `inside` marks the grid pixels that come from within the image (the rest is black padding,
// where no match is true).
cv::Mat Rectify(const std::vector<float>& grey, const Camera& camera, const StereoGeometry& g,
                const Grid& grid, bool left, cv::Mat& inside) {
  cv::Mat map_x(grid.rows, grid.cols, CV_32F), map_y(grid.rows, grid.cols, CV_32F);
  inside = cv::Mat(grid.rows, grid.cols, CV_8U);
  tbb::parallel_for(0, grid.rows, [&](int i) {
    for (int j = 0; j < grid.cols; ++j) {
      const double row = grid.row0 + i, column = grid.col0 + j;
      const Eigen::Vector2d p =
          OpenCvFromColmapPixel(left ? g.LeftPixel(row, column) : g.RightPixel(row, column));
      map_x.at<float>(i, j) = static_cast<float>(p.x());
      map_y.at<float>(i, j) = static_cast<float>(p.y());
      inside.at<std::uint8_t>(i, j) = p.x() >= 1 && p.y() >= 1 && p.x() <= camera.width - 2 &&
                                      p.y() <= camera.height - 2;
    }
  });
  const cv::Mat in(camera.height, camera.width, CV_32F, const_cast<float*>(grey.data()));
  cv::Mat out;
  cv::remap(in, out, map_x, map_y, cv::INTER_CUBIC, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

struct Search {
  int min_disparity = 0;
  int num_disparities = 16;
};

// The disparities of the depth range at the matching scale (SGBM's images are `scale` times the
// rectified ones).
Search DisparitySearch(const StereoGeometry& g, const DepthRange& range, const StereoOptions& o,
                       const std::string& name, double scale) {
  const double d_max = scale * g.DisparityFromDepth(range.min);
  const double d_min = scale * g.DisparityFromDepth(range.max);
  Search s;
  s.min_disparity = static_cast<int>(std::floor(d_min)) - 2;
  const int span = static_cast<int>(std::ceil(d_max)) + 2 - s.min_disparity;
  s.num_disparities = std::max(16, (span + 15) / 16 * 16);
  if (s.num_disparities > o.max_disparities) {
    spdlog::warn("mvs: {}: its depth range {:.3f}..{:.3f} m needs {} disparities; searching the "
                 "nearest {} (--max-disparities)", name, range.min, range.max, s.num_disparities,
                 o.max_disparities);
    s.num_disparities = o.max_disparities / 16 * 16;
    s.min_disparity = static_cast<int>(std::ceil(d_max)) + 2 - s.num_disparities;
  }
  return s;
}

// The image as SGBM's 8 bits after local contrast normalisation: each pixel's difference from
// its neighbourhood's mean in units of the neighbourhood's standard deviation, so that a
// low-contrast texture (a concrete floor, sediment in dim light) spans the 8 bits instead of two
// or three grey levels of them. A window of 0 keeps the plain grey levels.
cv::Mat Normalised8(const cv::Mat& grey, int window) {
  cv::Mat out;
  if (window == 0) {
    grey.convertTo(out, CV_8U, 255.0);
    return out;
  }
  cv::Mat mean, mean_sq;
  const cv::Size size(window, window);
  cv::boxFilter(grey, mean, CV_32F, size, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::boxFilter(grey.mul(grey), mean_sq, CV_32F, size, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::Mat variance = mean_sq - mean.mul(mean), deviation;
  cv::max(variance, 0, variance);
  cv::sqrt(variance, deviation);
  cv::Mat z = (grey - mean) / (deviation + 1e-3f);
  z.convertTo(out, CV_8U, 32.0, 128.0);  // +-4 deviations span the 8 bits (saturating)
  return out;
}

// SGBM's disparities (pixels; NaN where it found none). SGBM leaves the first
// min_disparity + num_disparities columns without a disparity, so both images are padded on that
// side by as many columns, which are cut off again.
cv::Mat Match(const cv::Mat& left, const cv::Mat& right, const Search& s, const StereoOptions& o) {
  const int pad = std::max(0, s.min_disparity + s.num_disparities);
  const cv::Mat l8 = Normalised8(left, o.contrast_window), r8 = Normalised8(right, o.contrast_window);
  cv::Mat lp, rp;
  cv::copyMakeBorder(l8, lp, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  cv::copyMakeBorder(r8, rp, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  const int area = o.block_size * o.block_size;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
      s.min_disparity, s.num_disparities, o.block_size, static_cast<int>(o.p1 * area),
      static_cast<int>(o.p2 * area), o.lr_max_diff, 63, o.uniqueness, o.speckle_window,
      static_cast<int>(std::lround(o.speckle_range)), cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat fixed;
  sgbm->compute(lp, rp, fixed);
  cv::Mat disparity(left.size(), CV_32F);
  const int invalid = (s.min_disparity - 1) * 16;
  for (int i = 0; i < left.rows; ++i) {
    for (int j = 0; j < left.cols; ++j) {
      const short d = fixed.at<short>(i, j + pad);
      // A match in the padding is no match: the right image has nothing there.
      const bool outside = j - d / 16.0 < 0;
      disparity.at<float>(i, j) = d <= invalid || outside ? kNan : d / 16.0f;
    }
  }
  return disparity;
}

// Refines one disparity by Gauss-Newton on the zero-mean window difference; returns the NCC of
// the final window (or -1 when the window leaves the image or the fit runs away).
float RefineOne(const cv::Mat& left, const cv::Mat& right, const cv::Mat& gradient, int i, int j,
                int radius, float reach, float& disparity) {
  const int n = 2 * radius + 1, cols = left.cols;
  if (i < radius || i + radius >= left.rows || j < radius || j + radius >= cols) return -1;
  float l[15 * 15], r[15 * 15], gr[15 * 15];
  const float start = disparity;
  float d = disparity, ncc = -1;
  for (int iteration = 0; iteration < 6; ++iteration) {
    const float x0 = static_cast<float>(j - radius) - d;
    if (x0 < 0 || x0 + n >= cols - 1) return -1;
    const int x = static_cast<int>(x0);
    const float t = x0 - static_cast<float>(x);
    float ml = 0, mr = 0, mg = 0;
    for (int a = 0; a < n; ++a) {
      const float* lrow = left.ptr<float>(i - radius + a) + (j - radius);
      const float* rrow = right.ptr<float>(i - radius + a) + x;
      const float* grow = gradient.ptr<float>(i - radius + a) + x;
      for (int b = 0; b < n; ++b) {
        const int k = a * n + b;
        l[k] = lrow[b];
        r[k] = rrow[b] * (1 - t) + rrow[b + 1] * t;
        gr[k] = grow[b] * (1 - t) + grow[b + 1] * t;
        ml += l[k], mr += r[k], mg += gr[k];
      }
    }
    const float inv = 1.0f / static_cast<float>(n * n);
    ml *= inv, mr *= inv, mg *= inv;
    float jj = 0, je = 0, ll = 0, rr = 0, lr = 0;
    for (int k = 0; k < n * n; ++k) {
      const float e = (r[k] - mr) - (l[k] - ml), jac = -(gr[k] - mg);  // d r / d disparity
      jj += jac * jac, je += jac * e;
      ll += (l[k] - ml) * (l[k] - ml), rr += (r[k] - mr) * (r[k] - mr), lr += (l[k] - ml) * (r[k] - mr);
    }
    ncc = ll > 0 && rr > 0 ? lr / std::sqrt(ll * rr) : -1;
    if (jj <= 1e-12f) break;
    const float step = -je / jj;
    d += std::clamp(step, -0.5f, 0.5f);
    if (std::abs(d - start) > reach) return -1;
    if (std::abs(step) < 1e-3f) break;
  }
  disparity = d;
  return ncc;
}

// Refined disparities and their NCC (NaN where dropped).
// `reach`: how far (pixels) a disparity may move, the matching's own uncertainty.
void Refine(const cv::Mat& left, const cv::Mat& right, const StereoOptions& o, float reach,
            cv::Mat& disparity, cv::Mat& confidence) {
  confidence = cv::Mat(disparity.size(), CV_32F, cv::Scalar(kNan));
  if (o.refine_radius == 0) {
    confidence.setTo(1.0f, disparity == disparity);  // not NaN
    return;
  }
  cv::Mat gradient;
  cv::Sobel(right, gradient, CV_32F, 1, 0, 3, 1.0 / 8.0);
  tbb::parallel_for(0, disparity.rows, [&](int i) {
    for (int j = 0; j < disparity.cols; ++j) {
      float& d = disparity.at<float>(i, j);
      if (!std::isfinite(d)) continue;
      const float ncc = RefineOne(left, right, gradient, i, j, o.refine_radius, reach, d);
      if (ncc < o.min_ncc) {
        d = kNan;
      } else {
        confidence.at<float>(i, j) = ncc;
      }
    }
  });
}

// Drops the disparities whose left pixel or matched right pixel lies in the padding outside an
// image: a match with black is no match.
void DropOutside(const cv::Mat& left_inside, const cv::Mat& right_inside, cv::Mat& disparity) {
  tbb::parallel_for(0, disparity.rows, [&](int i) {
    for (int j = 0; j < disparity.cols; ++j) {
      float& d = disparity.at<float>(i, j);
      if (!std::isfinite(d)) continue;
      const int jr = static_cast<int>(std::lround(j - d));
      if (!left_inside.at<std::uint8_t>(i, j) || jr < 0 || jr >= disparity.cols ||
          !right_inside.at<std::uint8_t>(i, jr)) {
        d = kNan;
      }
    }
  });
}

// Bilinear where the four neighbours agree within a pixel, else the nearest one.
float SampleDisparity(const cv::Mat& disparity, double gi, double gj) {
  const int i = static_cast<int>(std::floor(gi)), j = static_cast<int>(std::floor(gj));
  if (i < 0 || j < 0 || i + 1 >= disparity.rows || j + 1 >= disparity.cols) return kNan;
  const float ti = static_cast<float>(gi - i), tj = static_cast<float>(gj - j);
  const float a = disparity.at<float>(i, j), b = disparity.at<float>(i, j + 1);
  const float c = disparity.at<float>(i + 1, j), d = disparity.at<float>(i + 1, j + 1);
  const float lo = std::min({a, b, c, d}), hi = std::max({a, b, c, d});
  if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d) && hi - lo < 1) {
    return (a * (1 - tj) + b * tj) * (1 - ti) + (c * (1 - tj) + d * tj) * ti;
  }
  return disparity.at<float>(i + (ti < 0.5f ? 0 : 1), j + (tj < 0.5f ? 0 : 1));
}

}  // namespace

DepthMap StereoDepthMap(const StereoPair& pair, const StereoOptions& o) {
  Ensure(pair.left && pair.right && pair.left_image && pair.right_image, "StereoDepthMap: a pair");
  const DenseView& left = *pair.left;
  const Rigid3d right_from_left = pair.right->cam_from_world * left.cam_from_world.Inverse();
  const StereoGeometry g({left.source_camera, pair.right->source_camera, right_from_left});
  const Grid grid = RectifiedGrid(g, left.camera);
  cv::Mat l_inside, r_inside;
  const cv::Mat l = Rectify(GreyOf(*pair.left_image), left.source_camera, g, grid, true, l_inside);
  const cv::Mat r =
      Rectify(GreyOf(*pair.right_image), pair.right->source_camera, g, grid, false, r_inside);
  const double scale = std::min(1.0, static_cast<double>(o.match_width) / l.cols);
  cv::Mat disparity, confidence;
  if (scale < 1) {
    cv::Mat ls, rs, coarse;
    cv::resize(l, ls, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::resize(r, rs, cv::Size(), scale, scale, cv::INTER_AREA);
    coarse = Match(ls, rs, DisparitySearch(g, pair.range, o, left.name, scale), o);
    cv::resize(coarse, disparity, l.size(), 0, 0, cv::INTER_NEAREST);
    disparity *= 1.0 / scale;
  } else {
    disparity = Match(l, r, DisparitySearch(g, pair.range, o, left.name, 1.0), o);
  }
  Refine(l, r, o, static_cast<float>(1.0 / scale), disparity, confidence);
  DropOutside(l_inside, r_inside, disparity);

  DepthMap map;
  map.width = left.camera.width;
  map.height = left.camera.height;
  map.image_id = left.image_id;
  map.image_name = left.name;
  map.depth_min = static_cast<float>(pair.range.min);
  map.depth_max = static_cast<float>(pair.range.max);
  const std::size_t n = static_cast<std::size_t>(map.width) * map.height;
  map.depth.assign(n, kNan);
  map.confidence.assign(n, kNan);
  tbb::parallel_for(0, map.height, [&](int y) {
    for (int x = 0; x < map.width; ++x) {
      double rectified_z = 0;
      const RectifiedPoint p =
          g.RectifyLeftRay(CameraRayFromImage(left.camera, {x + 0.5, y + 0.5}), &rectified_z);
      const double gi = p.row - grid.row0, gj = p.column - grid.col0;
      const float d = SampleDisparity(disparity, gi, gj);
      if (!std::isfinite(d) || d <= 0) continue;
      const double depth = g.DepthFromDisparity(d) / rectified_z;
      const std::size_t k = static_cast<std::size_t>(y) * map.width + x;
      map.depth[k] = static_cast<float>(depth);
      map.confidence[k] = confidence.at<float>(static_cast<int>(std::lround(gi)),
                                               static_cast<int>(std::lround(gj)));
    }
  });
  ComputeNormals(left.camera, map);
  return map;
}

}  // namespace benthic
