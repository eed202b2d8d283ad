#include "water_refine.h"

#include <ceres/ceres.h>
#include <tbb/global_control.h>

#include <cmath>

namespace benthic {
namespace {

constexpr double kCauchyScale = 0.05;  // relative error at which an observation counts half

// (model / I - 1) for one observation and channel; parameters: log_rho, falloff, [log_gain],
// eta, veil.
class RelativeError : public ceres::CostFunction {
 public:
  // Parameter blocks: log_rho, [falloff], [log_gain], eta, veil.
  RelativeError(const WaterObs& o, int channel, bool has_gain)
      : o_(o), c_(channel), gain_(has_gain), shape_(!o.terms.empty()) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(1);
    if (shape_) mutable_parameter_block_sizes()->push_back(static_cast<int>(o.terms.size()));
    if (gain_) mutable_parameter_block_sizes()->push_back(1);
    mutable_parameter_block_sizes()->push_back(1);
    mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* p, double* residual, double** jacobians) const override {
    const std::size_t k = o_.terms.size();
    const int g = shape_ ? 2 : 1, e = g + (gain_ ? 1 : 0);
    double log_f = p[0][0];
    for (std::size_t i = 0; i < k; ++i) log_f += p[1][i] * o_.terms[i];
    if (gain_) log_f += p[g][0];
    const double eta = p[e][0], veil = p[e + 1][0];
    double lit = 0, lit_path = 0;  // sum E_l exp(-eta (d + r_l)), and its derivative's factor
    for (int l = 0; l < o_.lights.count; ++l) {
      const double path = o_.d + o_.lights.distance[l];
      const double term = o_.lights.irradiance[l] * std::exp(-eta * path);
      lit += term;
      lit_path += term * path;
    }
    const double gain = o_.vignetting * std::exp(log_f);
    const double surface = gain * lit;
    const double back = std::exp(-eta * o_.d);
    const double inv = 1 / o_.linear[c_];
    residual[0] = (surface + o_.vignetting * veil * (1 - back)) * inv - 1;
    if (!jacobians) return true;
    if (jacobians[0]) jacobians[0][0] = surface * inv;
    if (shape_ && jacobians[1]) {
      for (std::size_t i = 0; i < k; ++i) jacobians[1][i] = surface * o_.terms[i] * inv;
    }
    if (gain_ && jacobians[g]) jacobians[g][0] = surface * inv;
    if (jacobians[e]) {
      jacobians[e][0] = (-gain * lit_path + o_.vignetting * veil * o_.d * back) * inv;
    }
    if (jacobians[e + 1]) jacobians[e + 1][0] = o_.vignetting * (1 - back) * inv;
    return true;
  }

 private:
  const WaterObs& o_;
  int c_;
  bool gain_, shape_;
};

}  // namespace

double RefineWater(const std::vector<WaterObs>& obs, bool fit_water, WaterParams& params) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::CauchyLoss loss(kCauchyScale);
  for (const WaterObs& o : obs) {
    for (int c = 0; c < 3; ++c) {
      std::vector<double*> blocks = {&params.log_rho[o.group][c]};
      if (!o.terms.empty()) blocks.push_back(params.falloff[o.camera].data());
      if (o.camera > 0) blocks.push_back(&params.log_gain[o.camera]);
      blocks.push_back(&params.attenuation[c]);
      blocks.push_back(&params.veiling[c]);
      problem.AddResidualBlock(new RelativeError(o, c, o.camera > 0), &loss, blocks);
    }
  }
  for (int c = 0; c < 3; ++c) {
    for (double* x : {&params.attenuation[c], &params.veiling[c]}) {
      if (!problem.HasParameterBlock(x)) continue;
      if (fit_water) {
        problem.SetParameterLowerBound(x, 0, 0.0);
        if (x == &params.veiling[c]) problem.SetParameterUpperBound(x, 0, params.max_veiling[c]);
      } else {
        problem.SetParameterBlockConstant(x);
      }
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_SCHUR;  // the faces' reflectances eliminated first
  options.max_num_iterations = 100;
  options.num_threads = std::max<int>(
      1, static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return std::sqrt(2 * summary.final_cost / std::max<double>(1, summary.num_residuals));
}

}  // namespace benthic
