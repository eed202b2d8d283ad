#include "benthic/water/water.h"

#include <cmath>

#include "benthic/core/error.h"

namespace benthic {

void WaterProperties::Check(const std::string& source) const {
  const auto check = [&](const Rgb& v, const char* what) {
    for (double x : v) {
      if (!std::isfinite(x) || x < 0) {
        throw BadInput(source + ": water '" + name + "': " + what +
                       " must be finite and not negative, got " + std::to_string(x));
      }
    }
  };
  check(attenuation, "attenuation");
  check(backscatter, "backscatter");
  check(backscatter_coefficient, "backscatter coefficient");
}

WaterProperties WaterPreset(const std::string& name) {
  WaterProperties w;
  w.name = name;
  if (name == "pure") {
    // Pure water absorption at about 650, 530 and 460 nm; a faint blue veil.
    w.attenuation = {0.350, 0.036, 0.015};
    w.backscatter = {0.002, 0.010, 0.016};
  } else if (name == "coastal") {
    // Jerlov coastal-type water: dissolved matter takes the blue, particles scatter.
    w.attenuation = {0.45, 0.12, 0.20};
    w.backscatter = {0.008, 0.030, 0.030};
  } else if (name == "turbid") {
    w.attenuation = {0.80, 0.45, 0.55};
    w.backscatter = {0.030, 0.070, 0.060};
  } else {
    throw BadInput("unknown water type '" + name + "'; the presets are pure, coastal, turbid");
  }
  w.backscatter_coefficient = w.attenuation;
  return w;
}

std::vector<std::string> WaterPresetNames() { return {"pure", "coastal", "turbid"}; }

Rgb Transmission(const WaterProperties& water, double d) {
  Rgb t;
  for (int c = 0; c < 3; ++c) t[c] = std::exp(-water.attenuation[c] * d);
  return t;
}

Rgb Backscatter(const WaterProperties& water, double d) {
  Rgb s;
  for (int c = 0; c < 3; ++c) {
    s[c] = water.backscatter[c] * (1.0 - std::exp(-water.backscatter_coefficient[c] * d));
  }
  return s;
}

Rgb ObservedFromSurface(const WaterProperties& water, const Rgb& surface, double d) {
  const Rgb t = Transmission(water, d), s = Backscatter(water, d);
  Rgb out;
  for (int c = 0; c < 3; ++c) out[c] = surface[c] * t[c] + s[c];
  return out;
}

Rgb SurfaceFromObserved(const WaterProperties& water, const Rgb& observed, double d) {
  const Rgb t = Transmission(water, d), s = Backscatter(water, d);
  Rgb out;
  for (int c = 0; c < 3; ++c) out[c] = (observed[c] - s[c]) / t[c];
  return out;
}

}  // namespace benthic

namespace benthic {

Rgb ReflectanceFromObserved(const WaterProperties& water, const Rgb& observed, double d,
                            double light_distance) {
  Rgb out = SurfaceFromObserved(water, observed, d);
  const Rgb t = Transmission(water, light_distance);
  for (int c = 0; c < 3; ++c) out[c] /= t[c];
  return out;
}

}  // namespace benthic
