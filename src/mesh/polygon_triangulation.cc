#include "polygon_triangulation.h"

#include <limits>

namespace benthic {
namespace {

double Area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

}  // namespace

bool TriangulateLeastArea(std::span<const Eigen::Vector3d> points,
                          std::span<const std::uint32_t> masks,
                          std::vector<std::array<int, 3>>& triangles) {
  const int n = static_cast<int>(points.size());
  if (n < 3 || n > kMaxTriangulatedPolygon) return false;
  if (n == 3) {
    triangles.push_back({0, 1, 2});
    return true;
  }
  constexpr double kNone = std::numeric_limits<double>::infinity();
  // cost[i][j]: the least area of the sub-polygon i, i + 1, ..., j closed by the chord (i, j);
  // split[i][j]: the apex k of the triangle on that chord.
  thread_local std::vector<double> cost;
  thread_local std::vector<int> split;
  cost.assign(static_cast<std::size_t>(n) * n, kNone);
  split.assign(static_cast<std::size_t>(n) * n, -1);
  auto at = [n](int i, int j) { return static_cast<std::size_t>(i) * n + j; };
  // A chord (i, j) may be used: a polygon edge, or a diagonal whose ends share no bit.
  auto usable = [&](int i, int j) { return j == i + 1 || (i == 0 && j == n - 1) || !(masks[i] & masks[j]); };
  for (int i = 0; i + 1 < n; ++i) cost[at(i, i + 1)] = 0;
  for (int gap = 2; gap < n; ++gap) {
    for (int i = 0; i + gap < n; ++i) {
      const int j = i + gap;
      if (!usable(i, j)) continue;
      for (int k = i + 1; k < j; ++k) {
        const double c = cost[at(i, k)] + cost[at(k, j)];
        if (c == kNone) continue;
        const double total = c + Area(points[i], points[k], points[j]);
        if (total < cost[at(i, j)]) {
          cost[at(i, j)] = total;
          split[at(i, j)] = k;
        }
      }
    }
  }
  if (cost[at(0, n - 1)] == kNone) return false;
  thread_local std::vector<std::array<int, 2>> stack;
  stack.assign(1, {0, n - 1});
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int k = split[at(i, j)];
    triangles.push_back({i, k, j});
    stack.push_back({i, k});
    stack.push_back({k, j});
  }
  return true;
}

}  // namespace benthic
