#include "benthic/texture/atlas_packing.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "benthic/core/error.h"

namespace benthic {
namespace {

int NextPowerOfTwo(double x) {
  int p = 1;
  while (p < x) p *= 2;
  return p;
}

int RoundUp4(int x) { return (x + 3) / 4 * 4; }

}  // namespace

Packing PackRectangles(const std::vector<Eigen::Vector2i>& sizes, int max_size,
                       const std::string& option) {
  double area = 0;
  int widest = 1;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const Eigen::Vector2i& s = sizes[i];
    if (s.x() > max_size || s.y() > max_size) {
      throw BadInput(option + ": a chart (a patch of faces textured from one view, with its "
                     "padding) needs " + std::to_string(s.x()) + " x " + std::to_string(s.y()) +
                     " texels, more than a texture may hold; raise it");
    }
    area += static_cast<double>(s.x()) * s.y();
    widest = std::max(widest, s.x());
  }
  const int width = std::min(max_size, std::max(NextPowerOfTwo(widest),
                                                NextPowerOfTwo(std::sqrt(area * 1.1))));
  std::vector<int> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sizes[a].y() != sizes[b].y() ? sizes[a].y() > sizes[b].y() : sizes[a].x() > sizes[b].x();
  });
  Packing packing;
  packing.rects.resize(sizes.size());
  int atlas = 0, x = 0, shelf_y = 0, shelf_height = 0;
  packing.atlases.push_back({width, 0});
  for (int i : order) {
    const Eigen::Vector2i& s = sizes[i];
    if (x + s.x() > width) {  // the next shelf
      shelf_y += shelf_height;
      x = 0;
      shelf_height = 0;
    }
    if (shelf_y + s.y() > max_size) {  // the next texture
      packing.atlases.back().y() = std::min(max_size, RoundUp4(shelf_y));
      packing.atlases.push_back({width, 0});
      ++atlas;
      x = shelf_y = shelf_height = 0;
    }
    packing.rects[i] = {atlas, {x, shelf_y}};
    x += s.x();
    shelf_height = std::max(shelf_height, s.y());
  }
  packing.atlases.back().y() = std::min(max_size, std::max(4, RoundUp4(shelf_y + shelf_height)));
  return packing;
}

}  // namespace benthic
