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

std::array<double, kSelfCalibrationSize> SelfCalibrationBlock(
    const std::array<double, kIntrinsicsSize>& k) {
  return {k[0], k[2], k[3], k[4], k[5], k[6], k[7]};
}

void SetFromSelfCalibrationBlock(const std::array<double, kSelfCalibrationSize>& block,
                                 std::array<double, kIntrinsicsSize>& k) {
  k[1] = block[kFocal] * (k[1] / k[0]);
  k[0] = block[kFocal];
  k[2] = block[kCx];
  k[3] = block[kCy];
  k[4] = block[kK1];
  k[5] = block[kK2];
  k[6] = block[kP1];
  k[7] = block[kP2];
}

}  // namespace benthic
