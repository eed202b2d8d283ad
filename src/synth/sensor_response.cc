#include "sensor_response.h"

#include <cmath>

#include "benthic/synth/noise.h"

namespace benthic {

ResponseEncoder::ResponseEncoder(double gamma) : table_(kSteps + 1) {
  for (int i = 0; i <= kSteps; ++i) {
    table_[i] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(double(i) / kSteps, 1.0 / gamma)));
  }
}

Rgb MeasureSignal(const Rgb& signal, const RenderSettings& s, std::uint64_t noise_hash) {
  if (!s.noise) return signal;
  double normal[4];
  std::uint64_t h = noise_hash;
  for (int pair = 0; pair < 2; ++pair) {
    while (true) {
      h = HashMix(h);
      const double a = 2 * HashToUnit(h) - 1;
      h = HashMix(h);
      const double b = 2 * HashToUnit(h) - 1;
      const double r2 = a * a + b * b;
      if (r2 <= 0 || r2 >= 1) continue;
      const double f = std::sqrt(-2.0 * std::log(r2) / r2);
      normal[2 * pair] = a * f;
      normal[2 * pair + 1] = b * f;
      break;
    }
  }
  Rgb out;
  const double read2 = s.sensor.read_noise_e * s.sensor.read_noise_e;
  for (int c = 0; c < 3; ++c) {
    const double electrons = std::max(0.0, signal[c]) * s.sensor.full_well_e;
    out[c] = (electrons + std::sqrt(electrons + read2) * normal[c]) / s.sensor.full_well_e;
  }
  return out;
}

}  // namespace benthic
