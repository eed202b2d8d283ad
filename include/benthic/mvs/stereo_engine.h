#pragma once
// The stereo engine: one frame's depth map from its own calibrated pair.
//
//   1. rectify both images straight from the originals (one resampling) with the model's
//      cameras and the frame's right_from_left (camera/stereo_geometry.h);
//   2. semi-global matching with OpenCV's StereoSGBM over the disparities of the frame's depth
//      range (DepthRange, from the sparse points it sees), with OpenCV's left-right consistency
//      check (disp12MaxDiff) and speckle removal;
//   3. sub-pixel refinement of each disparity by a 1-D Gauss-Newton fit of the right window to
//      the left one (zero-mean, so a gain between the cameras does not bias it), which also
//      gives the confidence (the window's normalised cross-correlation);
//   4. depths resampled into the undistorted (PINHOLE) left camera, normals from them.
#include "benthic/core/options.h"
#include "benthic/image/depth_map.h"
#include "benthic/mvs/dense_image.h"
#include "benthic/mvs/workspace.h"

namespace benthic {

struct StereoOptions {
  int block_size = 5;            // SGBM's matching window (odd)
  double p1 = 8, p2 = 32;        // SGBM's smoothness penalties per window pixel (x block_size^2)
  int uniqueness = 10;           // per cent by which the best cost must beat the second
  int lr_max_diff = 1;           // pixels: the left-right check's tolerance
  int speckle_window = 100;      // regions of fewer pixels that differ from their
  double speckle_range = 2;      //   surroundings by more than this (pixels) are removed
  int max_disparities = 512;     // the widest disparity search (pixels)
  int match_width = 800;         // SGBM runs on images scaled to at most this width (pixels)
  int contrast_window = 15;      // local contrast normalisation before SGBM (pixels; 0: off)
  int refine_radius = 5;         // sub-pixel refinement window radius (0: SGBM's own parabola)
  double min_ncc = 0.3;          // refined windows correlating less are dropped

  void Register(OptionRegistry& registry);
};

struct StereoPair {
  const DenseView* left = nullptr;
  const DenseView* right = nullptr;
  const RgbImage* left_image = nullptr;   // the source images, distorted, as read
  const RgbImage* right_image = nullptr;
  DepthRange range;                       // left-camera depths to search
};

// The left view's depth map in its undistorted camera (depth, normals, confidence = NCC).
DepthMap StereoDepthMap(const StereoPair& pair, const StereoOptions& options);

}  // namespace benthic
