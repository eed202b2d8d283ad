#pragma once
// Filtering of one view's depth map: the multi-view check against its neighbours' maps, a
// maximum depth, and a median filter.
//
// Multi-view check: each pixel's point is projected into every neighbour map. A neighbour
// supports it when its depth there is the point's within `depth_tolerance` (relative); it
// contradicts it when its depth there is farther than the point by more than that, since it
// then saw through where the point is (a point behind the neighbour's surface is only hidden
// from it, which says nothing). A pixel stays when no more neighbours contradict it than
// support it, and at least `min_consistent` support it; a pixel that falls in no neighbour's
// image (the ends of a survey) stays when `keep_unseen`; one that falls in a neighbour's image
// where that map has no depth is unsupported.
#include <cstddef>
#include <utility>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/image/depth_map.h"
#include "benthic/mvs/workspace.h"

namespace benthic {

struct DepthFilterOptions {
  int min_consistent = 1;         // neighbour maps that must agree with a pixel (0: none)
  double depth_tolerance = 0.005;  // relative depth difference of agreeing maps
  bool keep_unseen = true;        // keep pixels that fall in no neighbour's image
  double max_depth = 0;           // metres; deeper pixels are dropped (0: no limit)
  int median_radius = 0;          // median filter radius over the kept depths (0: off)
};

struct DepthFilterCounts {
  std::size_t before = 0;
  std::size_t contradicted = 0;  // dropped: more neighbours saw through it than agreed
  std::size_t unsupported = 0;   // dropped: too few neighbours agreed
  std::size_t too_deep = 0;
  std::size_t after = 0;
};

using NeighbourMap = std::pair<const DenseView*, const DepthMap*>;

// Filters `map` (of `view`'s undistorted camera) in place; normals and confidence of dropped
// pixels become NaN.
DepthFilterCounts FilterDepthMap(DepthMap& map, const DenseView& view,
                                 const std::vector<NeighbourMap>& neighbours,
                                 const DepthFilterOptions& options);

}  // namespace benthic
