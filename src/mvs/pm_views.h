#pragma once
// PatchMatch's views at one pyramid level (mvs-internal): grey images as float arrays, each
// source's terms of the homography that a reference plane induces in it, and the bilinear
// sampler of the cost's inner loop.
//
// A plane n . X = rho of the reference camera (X = depth * ray) maps reference pixel p (COLMAP
// convention, homogeneous) to source pixel H p with
//   H = K_s (R + t n^T / rho) K_r^-1 = A + b (n^T K_r^-1) / rho,   A = K_s R K_r^-1, b = K_s t
// where (R, t) is src_from_ref. At the plane's own pixel, n . ray = rho / depth, so the centre
// maps to A p + b / depth; a window offset (dx, dy) adds dx H e_x + dy H e_y.
#include <Eigen/Core>
#include <vector>

#include "benthic/camera/rigid3d.h"
#include "benthic/image/depth_map.h"
#include "pm_planes.h"

namespace benthic::pm {

struct GreyImage {
  int width = 0, height = 0;
  std::vector<float> pixels;  // width * height, rows top to bottom
};

struct LevelView {
  GreyImage image;
  Pinhole camera;
};

struct SourceTerms {
  const GreyImage* image = nullptr;
  Pinhole camera;                 // K_s
  Eigen::Matrix3f a;              // K_s R K_r^-1
  Eigen::Vector3f b;              // K_s t
  Eigen::Matrix3f ref_from_src_rotation;
  Eigen::Vector3f ref_from_src_translation;
  const DepthMap* depth = nullptr;  // the geometric pass: this source's map (full resolution)
};

// The terms of `source` seen from `reference`; src_from_ref maps reference camera coordinates
// into the source's.
SourceTerms MakeSourceTerms(const LevelView& reference, const LevelView& source,
                            const Rigid3d& src_from_ref);

// An image's bilinear patches: for the square between the centres of pixel (x, y) and
// (x + 1, y + 1) (OpenCV's convention: pixel (i, j) at (i, j)), the four coefficients of
//   value(x + fx, y + fy) = a + b fx + c fy + d fx fy,   fx, fy in [0, 1]
// which is image/sampling.h's BilinearBlend of the four pixels, rearranged; one 16-byte load per
// sample in the cost's inner loop. The last column and row repeat the one before them.
struct BilinearTable {
  int width = 0, height = 0;
  std::vector<float> coefficients;  // a b c d per pixel, width * height * 4
};

BilinearTable MakeBilinearTable(const GreyImage& image);

}  // namespace benthic::pm
