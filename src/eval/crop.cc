#include "benthic/eval/crop.h"

namespace benthic {

Footprint FootprintOf(const Model& gt, double margin) {
  Footprint f;
  f.min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  f.max = -f.min;
  for (const auto& v : gt.vertices) {
    f.min = f.min.cwiseMin(v.head<2>());
    f.max = f.max.cwiseMax(v.head<2>());
  }
  f.min.array() -= margin;
  f.max.array() += margin;
  return f;
}

std::vector<bool> CropToFootprint(const std::vector<Eigen::Vector3d>& points,
                                  const Footprint& footprint) {
  std::vector<bool> keep(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keep[i] = footprint.Contains(points[i]);
  return keep;
}

}  // namespace benthic
