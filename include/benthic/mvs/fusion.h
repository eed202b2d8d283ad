#pragma once
// Fusion of filtered depth maps into one oriented point cloud (dense/fused.ply and COLMAP's
// fused.ply.vis).
//
// The views are visited in order; each of a view's pixels with a depth that no earlier point
// took starts a point: its 3D position is projected into the view's neighbours, and each
// neighbour pixel there whose own point agrees (depth within `depth_tolerance` of the
// projection's, normals within `max_normal_angle_deg`) joins it and is taken. A point is the mean
// of its pixels' positions, normals (renormalised), colours (from the undistorted images) and
// confidences; its scale is the mean footprint of its pixels (depth / focal length: the size of
// one pixel on the surface), what floating-scale meshing needs; its views are the images of its
// pixels' maps (a stereo map's partner image too). Points seen by fewer than `min_views` images
// are dropped, as are pixels without a normal (isolated depths).
//
// Memory: the depth maps and images come from a loader and only the most recently used
// `cache_views` stay in memory, so memory does not grow with the survey; what grows is one bit
// per pixel of every view (the pixels taken).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/image/depth_map.h"
#include "benthic/mvs/dense_image.h"
#include "benthic/mvs/workspace.h"

namespace benthic {

struct FusionOptions {
  int min_views = 2;                  // images that must see a point
  double depth_tolerance = 0.01;      // relative depth difference of pixels that join a point
  double max_normal_angle_deg = 30;   // largest angle between the normals of joining pixels
  int cache_views = 0;                // maps kept in memory (0: the most neighbours + 1)
};

struct FusionView {
  int view = -1;                        // index in the views
  std::vector<int> neighbours;          // views (with maps) its points are projected into
  std::vector<std::uint32_t> images;    // the images its map's pixels are seen by
};

struct LoadedView {
  DepthMap map;       // filtered, in the undistorted camera
  RgbImage image;     // undistorted
};
using ViewLoader = std::function<std::shared_ptr<const LoadedView>(int view)>;

struct FusionSummary {
  std::size_t pixels = 0;   // pixels with a depth, over every map
  std::size_t points = 0;
  std::size_t dropped = 0;  // points seen by fewer than min_views images, or without a normal
};

PointCloud FuseDepthMaps(const std::vector<DenseView>& views, const std::vector<FusionView>& order,
                         const ViewLoader& load, const FusionOptions& options,
                         ProgressSink& progress, FusionSummary* summary = nullptr);

}  // namespace benthic
