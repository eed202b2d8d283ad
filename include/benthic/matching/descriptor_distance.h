#pragma once
// Distances between SIFT descriptors stored as COLMAP's bytes (512 x a unit vector, see
// features/sift.h). Options state distances of unit descriptors (0 to 2, COLMAP's scale);
// the stored bytes are compared by their squared difference, kDescriptorScale^2 times larger.
#include <cstdint>

namespace benthic {

inline constexpr int kDescriptorLength = 128;
inline constexpr double kDescriptorScale = 512.0;

// Squared Euclidean distance of two 128-byte descriptors.
inline int DescriptorSsd(const std::uint8_t* a, const std::uint8_t* b) {
  int sum = 0;
  for (int i = 0; i < kDescriptorLength; ++i) {
    const int d = int{a[i]} - int{b[i]};
    sum += d * d;
  }
  return sum;
}

// The squared stored-byte distance that corresponds to a unit-descriptor distance.
inline double SsdFromUnitDistance(double distance) {
  return distance * distance * kDescriptorScale * kDescriptorScale;
}

}  // namespace benthic
