#pragma once
// Fitting the water model of water_compensation.h to the mesh's own observations (step 4 of
// texture.h): every surface point is seen from several ranges and image positions, and what
// changes between its views is the water, the lights and the lens, not the surface.
//
// For each observation o of a face p (its mean linear colour I, range d, incidence cos(theta),
// pixel x, camera) and channel c, the model of water_compensation.h predicts
//   I = exp(a_pc + log F_cam(x)) cos(theta) / d^2 exp(-2 eta_c d) + V(x) B'_c (1 - exp(-eta_c d))
// with a_pc = log rho_pc one unknown per face and channel and log F the falloff polynomial of the
// observation's camera (shared by the channels; a constant per camera after the first). It is
// fitted in two steps:
// 1. a linear start: without the veil, log I - log(cos(theta) / d^2) = a_pc + log F - 2 eta_c d
//    is linear; the a_pc are eliminated by centring each face's observations per channel, and
//    the falloff's coefficients and the three eta_c come from one weighted least-squares problem
//    (normal equations over the observations; weights I, as the noise of log I falls with the
//    signal), with Cauchy reweighting against shadows and specks (5 rounds, scale 1.4826 MAD);
// 2. every unknown at once (the a_pc, the falloff, eta, B' >= 0) by Ceres's Levenberg-Marquardt
//    on the relative errors model / I - 1 with a Cauchy loss (scale 0.05), the faces' a_pc
//    eliminated by the Schur complement (water_refine.h).
// On observations made by the model it recovers eta, B' and the falloff to 1 % (tests).
//
// With --water model, eta and B' are given and only the falloff is fitted. Observations with a
// channel near saturation (encoded above 0.98) or nearly black, or seen more obliquely than
// cos(theta) = 0.3, are left out.
#include <vector>

#include "benthic/mvs/workspace.h"
#include "benthic/texture/observations.h"
#include "benthic/texture/water_compensation.h"

namespace benthic {

struct WaterFitOptions {
  int falloff_degree = 4;
  double gamma = 2.2;
  bool fit_water = true;  // false: keep water's attenuation and veiling light, fit the falloff
};

struct WaterFit {
  WaterCompensation water;        // attenuation and veiling light (given or fitted)
  std::vector<Falloff> falloff;   // per view (views of one camera share theirs)
  std::size_t observations = 0;   // used in the fit
  std::size_t faces = 0;
  double residual = 0;            // the weighted RMS of y after the fit
};

// `water` holds the starting (or, without fit_water, the given) coefficients and the mode.
// BadInput when fewer than 50 faces have two usable views (nothing to fit).
WaterFit FitWater(const FaceObservations& observations, const std::vector<DenseView>& views,
                  const WaterCompensation& water, const WaterFitOptions& options);

// The gain that gives the restored face colours (each face's best view) the observed colours'
// mean brightness.
double BrightnessScale(const FaceObservations& observations, const WaterCompensation& water,
                       const std::vector<Falloff>& falloff);

}  // namespace benthic
