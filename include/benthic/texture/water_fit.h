#pragma once
// Fitting the water model of water_compensation.h to the mesh's own observations (step 4 of
// texture.h): every surface point is seen from several ranges and image positions, and what
// changes between its views is the water, the lights and the lens, not the surface.
//
// For each observation o of a face p (its mean linear colour I, range d, the lights at its
// centroid E_l, r_l (lights.h), pixel x, camera) and channel c, the model of
// water_compensation.h predicts
//   I = V(x) [exp(a_pc + log F_cam(x)) sum_l E_l exp(-eta_c (d + r_l)) + B'_c (1 - exp(-eta_c d))]
// with a_pc = log rho_pc one unknown per face and channel and log F the falloff polynomial of the
// observation's camera (shared by the channels; a constant per camera after the first). It is
// fitted in two steps:
// 1. a linear start: without the veil, and with the lights' paths replaced by their
//    irradiance-weighted mean r, log I - log(V sum E_l) = a_pc + log F - eta_c (d + r) is linear
//    (with eta given, the lights' term is exact); the a_pc are eliminated by centring each face's observations per channel, and
//    the falloff's coefficients and the three eta_c come from one weighted least-squares problem
//    (normal equations over the observations; weights I, as the noise of log I falls with the
//    signal), with Cauchy reweighting against shadows and specks (5 rounds, scale 1.4826 MAD);
// 2. every unknown at once (the a_pc, the falloff, eta, B') by Ceres's Levenberg-Marquardt on
//    the relative errors model / I - 1 with a Cauchy loss (scale 0.05), the faces' a_pc
//    eliminated by the Schur complement (water_refine.h). eta starts at least 0.02 per metre
//    (at eta = 0 the veil's term vanishes whatever B', a corner the refinement does not leave)
//    and B' at a tenth of the darkest 5 % of the observations (I / V); with --water estimate
//    the refinement is run again from B' at half and at nine tenths of what would make those
//    darkest observations all veil at the median range, and the least residual is kept (the
//    veil and the surface's decay trade against each other, most in turbid water). B' is kept between 0
//    and the brightest 1 % of I / V: where eta_c d is small the veil's term is B' eta_c d,
//    which a large B' with a small eta_c would otherwise trade against the surface's decay.
// Pure water leaves the veil of green and blue nearly undetermined (only B' eta counts, and
// it is small), which shifts the fitted eta of those channels by a few hundredths per metre;
// the restored colours hardly change with it.
// On observations made by the model it recovers eta, B' and the falloff to 1 % (tests).
//
// With --water model, eta and B' are given and only the falloff is fitted. Observations with a
// channel near saturation (encoded above 0.98) or nearly black, or lit less than a light at the
// camera lights a face turned 72 degrees from it (sum E_l d^2 < 0.3), are left out.
#include <vector>

#include "benthic/mvs/workspace.h"
#include "benthic/texture/observations.h"
#include "benthic/texture/texture_atlas.h"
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
// `lights` per view (empty: a light at each camera).
WaterFit FitWater(const FaceObservations& observations, const FaceGeometry& geometry,
                  const std::vector<DenseView>& views, const std::vector<ViewLights>& lights,
                  const WaterCompensation& water, const WaterFitOptions& options);

// The gain that gives the restored face colours (each face's best view, restored at its
// centroid with `colouring`'s falloff and lights) the observed colours' median brightness (the
// sum of the channels).
double BrightnessScale(const FaceObservations& observations, const FaceGeometry& geometry,
                       const std::vector<DenseView>& views, const WaterCompensation& water,
                       const TexelColouring& colouring);

}  // namespace benthic
