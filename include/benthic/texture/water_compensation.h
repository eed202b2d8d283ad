#pragma once
// Water-column compensation per texel (step 4 of texture.h): each texel's colour is turned back
// into the surface's reflectance with its range to the camera, through the water model of
// water/water.h (the one benthic-synth renders with), with the lights on the camera.
//
// What a camera records of a surface point at range d, pixel x, channel c, linear (value^gamma):
//   I_c = V(x) [F(x) rho_c sum_l E_l exp(-eta_c (d + r_l))  +  B'_c (1 - exp(-eta_c d))]
// - rho_c: the reflectance, up to one factor for the whole survey;
// - E_l, r_l: light l's irradiance at the point (its beam, the surface's Lambertian response,
//   the inverse square of its distance) and its distance (lights.h; by default one light at the
//   camera: E = cos(theta) / d^2, r = d);
// - exp(-eta_c (d + r_l)): the water's transmission over the light's path to the surface and
//   the view's back; eta the attenuation (water.h's; its backscatter coefficient k is taken
//   equal to it);
// - V(x): the lens's natural vignetting, cos^4 of the ray's angle off the optical axis;
// - F(x): what else falls off across the image (the lights' beam pattern when it is not given,
//   a lens's vignetting beyond cos^4), per camera, as log F(x) = sum of a_ij u^i v^j
//   (1 <= i + j <= degree; u, v the pixel position scaled to [-1, 1] over the image; F = 1 at
//   the centre of the first camera's image, the others' scaled by a gain of their own), fitted
//   over the survey (water_fit.h);
// - B'_c (1 - exp(-eta_c d)): the veiling light (water.h's backscatter B, in the image's linear
//   units: B' = exposure x B).
// This is benthic-synth's image formation (docs/synth.md) with the lights' intensities equal and
// their beams cos^m: with the survey's lights given, only F = 1 is left to find.
// Restore inverts it: rho_c = (I_c - V B'_c (1 - exp(-eta_c d))) / (V F sum_l E_l
// exp(-eta_c (d + r_l))), times `scale` (one gain for the survey, so that the texture's median
// brightness is the images'); the lights' term is at least 0.05 / d^2 exp(-2 eta_c d) (a point
// the lights hardly reach is not blown up).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "benthic/texture/lights.h"
#include "benthic/water/water.h"

namespace benthic {

// The falloff's terms u^i v^j, 1 <= i + j <= degree, in the order i + j = 1, 2, ..., i falling.
std::vector<double> FalloffTerms(int degree, double u, double v);
int FalloffTermCount(int degree);

struct Falloff {
  int width = 1, height = 1;        // the camera's image
  int degree = 0;
  std::vector<double> coefficients;  // of log F, one per FalloffTerms (empty: F = 1)
  double log_gain = 0;               // log F at the centre (the camera's gain against the first's)

  // (u, v) of a pixel (COLMAP convention): [-1, 1] across the image.
  Eigen::Vector2d Normalised(const Eigen::Vector2d& pixel) const;
  double Gain(const Eigen::Vector2d& pixel) const;  // F(x)
};

// sum_l E_l exp(-eta (d + r_l)) with its floor: the lights' share of what the camera records.
double LightTerm(const LightPaths& lights, double attenuation, double range);

// What the inversion needs of one texel.
struct TexelGeometry {
  const Falloff* falloff = nullptr;  // its view's camera's (nullptr: F = 1)
  Eigen::Vector2d pixel{0, 0};       // COLMAP convention
  double range = 1;                  // metres, camera centre to the surface point
  LightPaths lights;                 // the lights at the point (lights.h)
  double cos_axis = 1;               // the ray . the optical axis
};

struct WaterCompensation {
  std::string mode = "none";  // none: Restore returns its input; model or estimate
  Rgb attenuation{0, 0, 0};   // eta per metre
  Rgb veiling{0, 0, 0};       // B', linear image units
  double scale = 1;           // the restored reflectances' gain

  // Linear colour in, reflectance times `scale` out (the input itself with mode none).
  Eigen::Vector3f Restore(const Eigen::Vector3f& linear, const TexelGeometry& texel) const;
  // "eta = (0.350, 0.036, 0.015) /m, B' = (...)" for the log.
  std::string Describe() const;
};

}  // namespace benthic
