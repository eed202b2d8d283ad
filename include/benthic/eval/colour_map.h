#pragma once
// The error colour scale of errors.ply, heatmap.png and histogram.svg: a blue - cyan - green -
// yellow - red ramp (like the study's figures) from 0 to `clip` metres; errors at or above
// `clip` are red.
#include <Eigen/Core>
#include <vector>

namespace benthic {

// 0..1 RGB; any error (negative: blue, infinite or NaN: red) and any clip above 0.
Eigen::Vector3f ErrorColour(double error, double clip);

struct LegendStop {
  double value;            // metres
  Eigen::Vector3f colour;  // 0..1 RGB
};
// The ramp's key colours with the errors they stand for (written into metrics.json).
std::vector<LegendStop> ErrorLegend(double clip);

}  // namespace benthic
