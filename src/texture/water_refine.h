#pragma once
// The joint refinement of the water fit (water_fit.h): every parameter at once by Ceres's
// Levenberg-Marquardt, from the linear fit's start. Private to the texture module.
#include <Eigen/Core>
#include <vector>

#include "benthic/texture/lights.h"
#include "benthic/water/water.h"

namespace benthic {

// One observation of a face, as the fit uses it.
struct WaterObs {
  int group = 0;   // the face's index among the fit's faces (a face's observations are consecutive)
  int camera = 0;
  double d = 0, vignetting = 0;
  LightPaths lights;
  Eigen::Vector3d linear;
  std::vector<double> terms;  // the falloff's terms at its pixel
};

struct WaterParams {
  std::vector<Eigen::Vector3d> log_rho;     // per face (group) and channel
  std::vector<std::vector<double>> falloff;  // per camera: the coefficients of log F
  std::vector<double> log_gain;              // per camera (the first stays 0)
  Rgb attenuation{0, 0, 0};
  Rgb veiling{0, 0, 0};
  Rgb max_veiling{1, 1, 1};  // the veil's upper bounds (fitted)
};

// Minimises, over the observations o and channels c, the Cauchy-robust sum of squared relative
// errors (model / I - 1)^2, model = exp(log_rho + log F) sum_l E_l exp(-eta (d + r_l))
// + V B' (1 - exp(-eta d)), with eta and B' not negative. `fit_water` false holds eta and B'.
// Returns the final RMS relative error.
double RefineWater(const std::vector<WaterObs>& obs, bool fit_water, WaterParams& params);

}  // namespace benthic
