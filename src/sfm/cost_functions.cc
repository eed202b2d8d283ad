#include "benthic/sfm/cost_functions.h"

#include <algorithm>

#include "benthic/core/error.h"

namespace benthic {

std::array<double, kIntrinsicsSize> IntrinsicsBlock(const Camera& camera) {
  std::array<double, kIntrinsicsSize> block{};
  Ensure(camera.params.size() <= block.size() && camera.params.size() >= 4,
         "camera " + std::to_string(camera.camera_id.value) + " has an unexpected parameter count");
  std::copy(camera.params.begin(), camera.params.end(), block.begin());
  return block;
}

void SetFromIntrinsicsBlock(const std::array<double, kIntrinsicsSize>& block, Camera& camera) {
  std::copy(block.begin(), block.begin() + camera.params.size(), camera.params.begin());
}

}  // namespace benthic
