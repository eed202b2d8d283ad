#pragma once
// --crop gt-bbox: only what lies over the ground truth counts. The footprint is the axis-aligned
// bounding box of the ground-truth vertices in x and y (the world's horizontal plane; z is up in
// benthic-synth's world), grown by `margin` metres on every side; a model sample is kept when
// its aligned (x, y) lies inside, whatever its height. The ground-truth samples are all inside
// by construction, so completeness is unchanged.
#include <vector>

#include "benthic/eval/model.h"

namespace benthic {

struct Footprint {
  Eigen::Vector2d min, max;
  bool Contains(const Eigen::Vector3d& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};
Footprint FootprintOf(const Model& gt, double margin = 0);

// keep[i] is true for the points inside the footprint.
std::vector<bool> CropToFootprint(const std::vector<Eigen::Vector3d>& points,
                                  const Footprint& footprint);

}  // namespace benthic
