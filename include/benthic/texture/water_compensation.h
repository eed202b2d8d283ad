#pragma once
// Water-column compensation per texel (step 4 of texture.h): each texel's colour is turned back
// into the surface's reflectance with its range to the camera, through the water model of
// water/water.h (the one benthic-synth renders with), with the lights on the camera.
//
// What a camera records of a surface point at range d, pixel x, incidence cos(theta), channel c,
// linear (value^gamma):
//   I_c = F(x) rho_c cos(theta) / d^2 exp(-eta_c 2 d)  +  V(x) B'_c (1 - exp(-eta_c d))
// - rho_c: the reflectance, up to one factor for the whole survey;
// - exp(-eta_c 2 d): the water's transmission over the light's path to the surface and back
//   (lights beside the camera: the light's path is taken as long as the view's); eta the
//   attenuation (water.h's attenuation; its backscatter coefficient k is taken equal to it);
// - cos(theta) / d^2: the lights' inverse-square falloff and the surface's Lambertian response
//   to light from the camera's direction;
// - F(x): the lights' beam pattern and the lens's vignetting across the image, per camera, as
//   log F(x) = sum of a_ij u^i v^j (1 <= i + j <= degree; u, v the pixel position scaled to
//   [-1, 1] over the image; F = 1 at the centre of the first camera's image, the others' scaled
//   by a gain of their own), fitted over the survey (water_fit.h);
// - V(x) B'_c (1 - exp(-eta_c d)): the veiling light (water.h's backscatter B, in the image's
//   linear units: B' = exposure x B), seen through the lens's natural vignetting V = cos^4 of
//   the ray's angle off the optical axis.
// Restore inverts it: rho_c = (I_c - V B'_c (1 - exp(-eta_c d))) / (F cos(theta) / d^2
// exp(-2 eta_c d)), times `scale` (one gain for the survey, so that the texture's mean
// brightness is the images'), with cos(theta) at least 0.2.
#include <string>
#include <vector>

#include <Eigen/Core>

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

// What the inversion needs of one texel.
struct TexelGeometry {
  const Falloff* falloff = nullptr;  // its view's camera's (nullptr: F = 1)
  Eigen::Vector2d pixel{0, 0};       // COLMAP convention
  double range = 1;                  // metres, camera centre to the surface point
  double cos_incidence = 1;          // the surface normal . the direction to the camera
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
