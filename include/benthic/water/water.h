#pragma once
// The water column: how light of each colour channel is lost and scattered between a surface
// and the camera. One definition shared by the renderer (benthic-synth) and the corrections
// (benthic-colour, texturing), so that what is simulated is exactly what is inverted.
//
// For a path of length d through water, channel c:
//   transmission      T_c(d) = exp(-eta_c d)
//   backscatter       S_c(d) = B_c (1 - exp(-k_c d))            (Jaffe-McGlamery form)
//   observed          I_c    = J_c T_c(d) + S_c(d)               (forward model)
//   restored          J_c    = (I_c - S_c(d)) / T_c(d)           (inverse, given d per pixel)
// eta is the attenuation coefficient (1/m), B the veiling light (the value of an infinitely
// distant pixel, in the same units as I), k the backscatter coefficient (1/m).
#include <array>
#include <string>
#include <vector>

namespace benthic {

using Rgb = std::array<double, 3>;  // red, green, blue

struct WaterProperties {
  std::string name;
  Rgb attenuation{0.350, 0.036, 0.015};  // eta per metre (defaults: pure water)
  Rgb backscatter{0.0, 0.0, 0.0};        // B: veiling light, linear units of the image
  Rgb backscatter_coefficient{0.350, 0.036, 0.015};  // k per metre

  // Throws BadInput naming `source` when a coefficient is negative or not finite.
  void Check(const std::string& source) const;
};

// Presets: "pure" (red 0.350, green 0.036, blue 0.015 per metre), "coastal", "turbid".
// Throws BadInput for another name.
WaterProperties WaterPreset(const std::string& name);
std::vector<std::string> WaterPresetNames();

Rgb Transmission(const WaterProperties& water, double distance_m);
Rgb Backscatter(const WaterProperties& water, double distance_m);
// I = J T(d) + S(d)
Rgb ObservedFromSurface(const WaterProperties& water, const Rgb& surface, double distance_m);
// J = (I - S(d)) / T(d)
Rgb SurfaceFromObserved(const WaterProperties& water, const Rgb& observed, double distance_m);

// For a scene lit by lights on the camera: the light also crossed `light_distance_m` of water
// on its way to the surface, so the reflectance (up to the achromatic irradiance) is
//   R = (I - S(d)) / (T(d) T(d_light)).
Rgb ReflectanceFromObserved(const WaterProperties& water, const Rgb& observed, double distance_m,
                            double light_distance_m);

}  // namespace benthic
