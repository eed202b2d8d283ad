#pragma once
// The sensor model of the renderer (internal to the synth module; the last three equations of
// renderer.h): the photon and read noise of a sensor reading, and the camera response that
// encodes a reading in 8 bits.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "benthic/synth/renderer.h"

namespace benthic {

// value = round(255 * signal^(1/gamma)) through a table over [0, 1].
class ResponseEncoder {
 public:
  explicit ResponseEncoder(double gamma);
  std::uint8_t operator()(double signal) const {  // inline: called for every pixel's channels
    return table_[static_cast<int>(std::clamp(signal, 0.0, 1.0) * kSteps + 0.5)];
  }

 private:
  static constexpr int kSteps = 1 << 16;
  std::vector<std::uint8_t> table_;
};

// What the sensor reads for a noise-free `signal` in each channel: photon and read noise. Their
// sum is normal with variance electrons + read_noise^2. The deviates come in pairs from
// Marsaglia's polar method on a chain of hashes that starts at `noise_hash`. Without
// `settings.noise`, the signal itself.
Rgb MeasureSignal(const Rgb& signal, const RenderSettings& settings, std::uint64_t noise_hash);

}  // namespace benthic
