// Step 4 of texture.h: the water model and the lights' falloff fitted to the observations
// (water_fit.h).
#include "benthic/texture/water_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "water_refine.h"

namespace benthic {
namespace {

constexpr double kMinLit = 0.3;
constexpr double kMinStartAttenuation = 0.02;  // per metre
constexpr double kVeilStart = 0.1;             // of the darkest observations
constexpr double kSaturated = 0.98;      // encoded
constexpr double kDark = 1e-4;           // linear
constexpr int kMaxViewsPerFace = 24;     // spread over the face's ranges
constexpr int kRobustRounds = 5;
constexpr double kCauchy = 2.385;
constexpr int kEtaRounds = 8;
constexpr std::size_t kMinFaces = 50;

using Obs = WaterObs;

struct ChannelSums {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  double s = 0, w = 0;
};

class Fitter {
 public:
  Fitter(std::vector<Obs> obs, int groups, int cameras, int terms, bool fit_eta)
      : obs_(std::move(obs)), groups_(groups), cameras_(cameras), terms_(terms), fit_eta_(fit_eta) {
    params_ = cameras_ * terms_ + (cameras_ - 1) + (fit_eta_ ? 3 : 0);
    for (auto& r : robust_) r.assign(obs_.size(), 1.0);
  }

  int Params() const { return params_; }
  std::size_t Size() const { return obs_.size(); }

  // y and base weight of observation o in channel c (weight 0 when it is not usable).
  std::pair<double, double> YW(const Obs& o, int c, const WaterCompensation& w) const {
    const double veil = o.vignetting * w.veiling[c] * (1 - std::exp(-w.attenuation[c] * o.d));
    const double s = o.linear[c] - veil;
    if (!(s > 0.05 * o.linear[c])) return {0, 0};
    // With eta given the lights' term is exact; fitted, it is linear in eta through the
    // irradiance-weighted light path.
    const double y = fit_eta_
                         ? std::log(s) - std::log(o.vignetting * o.lights.TotalIrradiance())
                         : std::log(s) - std::log(o.vignetting * LightTerm(o.lights, w.attenuation[c], o.d));
    return {y, s};
  }

  // The regressors of observation o in channel c: (index, value) pairs.
  void Z(const Obs& o, int c, std::vector<std::pair<int, double>>& z) const {
    z.clear();
    const int base = o.camera * terms_;
    for (int k = 0; k < terms_; ++k) z.emplace_back(base + k, o.terms[k]);
    if (o.camera > 0) z.emplace_back(cameras_ * terms_ + o.camera - 1, 1.0);
    if (fit_eta_) z.emplace_back(cameras_ * terms_ + cameras_ - 1 + c, -(o.d + o.lights.MeanDistance()));
  }

  ChannelSums Sums(int c, const WaterCompensation& w) const {
    ChannelSums sums{Eigen::MatrixXd::Zero(params_, params_), Eigen::VectorXd::Zero(params_), 0, 0};
    std::vector<std::pair<int, double>> z;
    std::size_t o = 0;
    while (o < obs_.size()) {  // one face (group) at a time: its observations are consecutive
      const int g = obs_[o].group;
      double W = 0, Y = 0;
      Eigen::VectorXd Zs = Eigen::VectorXd::Zero(params_);
      for (; o < obs_.size() && obs_[o].group == g; ++o) {
        const auto [y, base] = YW(obs_[o], c, w);
        const double wt = base * robust_[c][o];
        if (wt <= 0) continue;
        Z(obs_[o], c, z);
        for (const auto& [i, vi] : z) {
          for (const auto& [j, vj] : z) sums.a(i, j) += wt * vi * vj;
          sums.b[i] += wt * vi * y;
          Zs[i] += wt * vi;
        }
        sums.s += wt * y * y;
        W += wt;
        Y += wt * y;
      }
      if (W <= 0) continue;
      sums.a -= Zs * Zs.transpose() / W;
      sums.b -= Zs * Y / W;
      sums.s -= Y * Y / W;
      sums.w += W;
    }
    return sums;
  }

  Eigen::VectorXd Solve(const std::array<ChannelSums, 3>& sums) const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(params_, params_) * 1e-9;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(params_);
    for (const ChannelSums& s : sums) {
      a += s.a;
      b += s.b;
    }
    return a.ldlt().solve(b);
  }

  static double Objective(const std::array<ChannelSums, 3>& sums, const Eigen::VectorXd& x) {
    double r = 0, w = 0;
    for (const ChannelSums& s : sums) {
      r += s.s - 2 * x.dot(s.b) + x.dot(s.a * x);
      w += s.w;
    }
    return w > 0 ? r / w : 0;
  }

  // New Cauchy weights from the residuals of fit x; returns the weighted RMS residual.
  double Reweight(const Eigen::VectorXd& x, const WaterCompensation& w) {
    std::vector<double> residuals[3];
    std::vector<std::pair<int, double>> z;
    for (int c = 0; c < 3; ++c) {
      residuals[c].assign(obs_.size(), std::numeric_limits<double>::quiet_NaN());
      std::size_t o = 0;
      while (o < obs_.size()) {
        const int g = obs_[o].group;
        const std::size_t first = o;
        double W = 0, R = 0;
        for (; o < obs_.size() && obs_[o].group == g; ++o) {
          const auto [y, base] = YW(obs_[o], c, w);
          if (base <= 0) continue;
          Z(obs_[o], c, z);
          double fit = 0;
          for (const auto& [i, v] : z) fit += v * x[i];
          residuals[c][o] = y - fit;
          W += base * robust_[c][o];
          R += base * robust_[c][o] * (y - fit);
        }
        for (std::size_t k = first; k < o && W > 0; ++k) residuals[c][k] -= R / W;  // centred
      }
    }
    std::vector<double> all;
    for (const auto& r : residuals) {
      for (double v : r) {
        if (std::isfinite(v)) all.push_back(std::abs(v));
      }
    }
    if (all.empty()) return 0;
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    const double sigma = std::max(1e-6, 1.4826 * all[all.size() / 2]);
    double sum = 0, weight = 0;
    for (int c = 0; c < 3; ++c) {
      for (std::size_t o = 0; o < obs_.size(); ++o) {
        const double r = residuals[c][o];
        if (!std::isfinite(r)) continue;
        robust_[c][o] = 1 / (1 + (r / (kCauchy * sigma)) * (r / (kCauchy * sigma)));
        sum += robust_[c][o] * r * r;
        weight += robust_[c][o];
      }
    }
    return std::sqrt(sum / std::max(weight, 1e-12));
  }

  // Each face's log reflectance per channel, a_pc, given fit x: the weighted mean of y - z.x.
  std::vector<Eigen::Vector3d> FaceTerms(const Eigen::VectorXd& x, const WaterCompensation& w) const {
    std::vector<Eigen::Vector3d> a(groups_, Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> weight(groups_, Eigen::Vector3d::Zero());
    std::vector<std::pair<int, double>> z;
    for (int c = 0; c < 3; ++c) {
      for (std::size_t o = 0; o < obs_.size(); ++o) {
        const auto [y, base] = YW(obs_[o], c, w);
        if (base <= 0) continue;
        Z(obs_[o], c, z);
        double fit = 0;
        for (const auto& [i, v] : z) fit += v * x[i];
        const double wt = base * robust_[c][o];
        a[obs_[o].group][c] += wt * (y - fit);
        weight[obs_[o].group][c] += wt;
      }
    }
    for (int g = 0; g < groups_; ++g) {
      for (int c = 0; c < 3; ++c) a[g][c] = weight[g][c] > 0 ? a[g][c] / weight[g][c] : std::log(0.1);
    }
    return a;
  }

  const std::vector<Obs>& Observations() const { return obs_; }

 private:
  std::vector<Obs> obs_;
  int groups_, cameras_, terms_;
  bool fit_eta_;
  int params_ = 0;
  std::array<std::vector<double>, 3> robust_;
};

// The usable observations of the fit's faces (at most kMaxViewsPerFace each, spread over their
// ranges), grouped by face; `camera_of_view` maps views to camera indices.
std::vector<Obs> Gather(const FaceObservations& observations, const FaceGeometry& geometry,
                        const std::vector<DenseView>& views, const std::vector<ViewLights>& lights,
                        const std::vector<int>& camera_of_view, int degree, double gamma,
                        int* faces) {
  const double saturated = std::pow(kSaturated, gamma);
  std::vector<Obs> out;
  *faces = 0;
  for (int f : observations.fit_faces) {
    std::vector<const FaceObservation*> usable;
    for (const FaceObservation& o : observations.faces[f]) {
      if (o.colour.maxCoeff() < saturated && o.colour.minCoeff() > kDark) {
        usable.push_back(&o);
      }
    }
    if (usable.size() < 2) continue;
    std::sort(usable.begin(), usable.end(), [](auto* a, auto* b) { return a->range < b->range; });
    const std::size_t keep = std::min<std::size_t>(usable.size(), kMaxViewsPerFace);
    bool added = false;
    for (std::size_t k = 0; k < keep; ++k) {
      const FaceObservation& o = *usable[k * (usable.size() - 1) / std::max<std::size_t>(1, keep - 1)];
      const Camera& camera = views[o.view].source_camera;
      Falloff shape{camera.width, camera.height, degree, {}, 0};
      const Eigen::Vector2d uv = shape.Normalised(o.pixel.cast<double>());
      static const ViewLights kAtTheCamera;
      const LightPaths paths =
          LightPathsAt(lights.empty() ? kAtTheCamera : lights[o.view], CentreOf(views[o.view].cam_from_world),
                       geometry.centroids[f], geometry.normals[f]);
      // Lit at least as a light at the camera lights a face turned 72 degrees away.
      if (paths.TotalIrradiance() * o.range * o.range < kMinLit) continue;
      out.push_back({*faces, camera_of_view[o.view], o.range,
                     std::pow(static_cast<double>(o.cos_axis), 4), paths, o.colour.cast<double>(),
                     FalloffTerms(degree, uv.x(), uv.y())});
      added = true;
    }
    *faces += added;
  }
  return out;
}

// Step 1 of the fit: the linear fit in log space (veil fixed), eta settled by refitting (its
// shape in the veil term), with Cauchy reweighting; then the refinement's starting point.
WaterParams LinearStart(const std::vector<Obs>& obs, int faces, int cameras, int terms,
                        const WaterFitOptions& options, WaterCompensation& water) {
  Fitter fitter(obs, faces, cameras, terms, options.fit_water);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(fitter.Params());
  for (int round = 0; round < kRobustRounds; ++round) {
    for (int eta_round = 0; eta_round < (options.fit_water ? kEtaRounds : 1); ++eta_round) {
      const std::array<ChannelSums, 3> sums{fitter.Sums(0, water), fitter.Sums(1, water),
                                            fitter.Sums(2, water)};
      x = fitter.Solve(sums);
      if (!options.fit_water) break;
      for (int c = 0; c < 3; ++c) water.attenuation[c] = x[cameras * terms + cameras - 1 + c];
    }
    fitter.Reweight(x, water);
  }
  WaterParams params;
  params.log_rho = fitter.FaceTerms(x, water);
  params.falloff.resize(cameras);
  params.log_gain.assign(cameras, 0.0);
  for (int j = 0; j < cameras; ++j) {
    for (int k = 0; k < terms; ++k) params.falloff[j].push_back(x[j * terms + k]);
    if (j > 0) params.log_gain[j] = x[cameras * terms + j - 1];
  }
  params.attenuation = water.attenuation;
  params.veiling = water.veiling;  // model: the given veil
  if (options.fit_water) {
    // Away from eta = 0, where the veil's term vanishes whatever B' (a corner the refinement
    // cannot leave); B' starts at a tenth of the darkest 5 % of the observations and is at most
    // as bright as the brightest 1 % (per channel, over the vignetting).
    for (double& eta : params.attenuation) eta = std::max(eta, kMinStartAttenuation);
    for (int c = 0; c < 3; ++c) {
      std::vector<double> level;
      for (const Obs& o : obs) level.push_back(o.linear[c] / o.vignetting);
      std::sort(level.begin(), level.end());
      params.veiling[c] = kVeilStart * level[level.size() / 20];
      params.max_veiling[c] = level[level.size() - 1 - level.size() / 100];
    }
  }
  return params;
}

// Further starting points of the refinement (estimate only): the linear start with the veil at
// half and at nine tenths of what would make the darkest 5 % of the observations all veil at the
// median range.
std::vector<WaterParams> VeilStarts(const std::vector<Obs>& obs, const WaterParams& linear,
                                    const WaterFitOptions& options) {
  if (!options.fit_water) return {};
  std::vector<double> ranges;
  for (const Obs& o : obs) ranges.push_back(o.d);
  std::nth_element(ranges.begin(), ranges.begin() + ranges.size() / 2, ranges.end());
  const double d = ranges[ranges.size() / 2];
  std::vector<WaterParams> starts;
  for (double share : {0.5, 0.9}) {
    WaterParams p = linear;
    for (int c = 0; c < 3; ++c) {
      const double dark = linear.veiling[c] / kVeilStart;  // LinearStart's darkest 5 %
      p.veiling[c] = std::min(p.max_veiling[c], share * dark / (1 - std::exp(-p.attenuation[c] * d)));
    }
    starts.push_back(p);
  }
  return starts;
}

}  // namespace

WaterFit FitWater(const FaceObservations& observations, const FaceGeometry& geometry,
                  const std::vector<DenseView>& views, const std::vector<ViewLights>& lights,
                  const WaterCompensation& water, const WaterFitOptions& options) {
  std::map<CameraId, int> camera_index;
  std::vector<int> camera_of_view;
  for (const DenseView& v : views) {
    camera_of_view.push_back(camera_index.emplace(v.source_camera.camera_id,
                                                  static_cast<int>(camera_index.size())).first->second);
  }
  const int cameras = static_cast<int>(camera_index.size());
  const int terms = FalloffTermCount(options.falloff_degree);
  int faces = 0;
  std::vector<Obs> obs = Gather(observations, geometry, views, lights, camera_of_view,
                                options.falloff_degree, options.gamma, &faces);
  if (static_cast<std::size_t>(faces) < kMinFaces) {
    throw BadInput("--water " + water.mode + ": only " + std::to_string(faces) + " faces are seen "
                   "well by two or more views, too few to fit the lights' falloff and the water; "
                   "use --water none, or raise --fit-faces");
  }
  WaterFit fit;
  fit.faces = static_cast<std::size_t>(faces);
  fit.observations = obs.size();
  fit.water = water;
  if (options.fit_water) fit.water.veiling = {0, 0, 0};  // the linear start has no veil
  // 1. The linear fit in log space, then 2. everything at once from there (water_refine.h).
  const WaterParams linear = LinearStart(obs, faces, cameras, terms, options, fit.water);
  WaterParams params = linear;
  fit.residual = RefineWater(obs, options.fit_water, params);
  for (const WaterParams& start : VeilStarts(obs, linear, options)) {
    // The veil's term and the surface's decay can trade against each other (most in turbid
    // water): the refinement from other veils, the least residual kept.
    WaterParams p = start;
    const double residual = RefineWater(obs, true, p);
    spdlog::debug("texture: water fit from the veil ({:.4f}, {:.4f}, {:.4f}): residual {:.6f}, "
                  "attenuation ({:.4f}, {:.4f}, {:.4f})", start.veiling[0], start.veiling[1],
                  start.veiling[2], residual, p.attenuation[0], p.attenuation[1], p.attenuation[2]);
    if (residual < fit.residual) {
      fit.residual = residual;
      params = p;
    }
  }
  fit.water.attenuation = params.attenuation;
  fit.water.veiling = params.veiling;
  std::vector<Falloff> per_camera(cameras);
  for (const DenseView& v : views) {
    const int j = camera_of_view[&v - views.data()];
    Falloff& f = per_camera[j];
    f = {v.source_camera.width, v.source_camera.height, options.falloff_degree, {}, 0};
    f.coefficients = params.falloff[j];
    f.log_gain = params.log_gain[j];
  }
  for (std::size_t v = 0; v < views.size(); ++v) fit.falloff.push_back(per_camera[camera_of_view[v]]);
  return fit;
}

double BrightnessScale(const FaceObservations& observations, const FaceGeometry& geometry,
                       const std::vector<DenseView>& views, const WaterCompensation& water,
                       const TexelColouring& colouring) {
  WaterCompensation unscaled = water;
  unscaled.scale = 1;
  std::vector<ViewFrame> frames;
  for (const DenseView& v : views) frames.emplace_back(v);
  // The ratio of the medians: a few faces the lights hardly reach restore far too bright and
  // would pull a ratio of means.
  std::vector<double> observed, restored;
  const std::size_t stride = std::max<std::size_t>(1, observations.faces.size() / 100000);
  for (std::size_t f = 0; f < observations.faces.size(); f += stride) {
    if (observations.faces[f].empty()) continue;
    const FaceObservation& o = observations.faces[f].front();
    const TexelGeometry t = colouring.Geometry(o.view, frames[o.view], geometry,
                                               static_cast<int>(f), geometry.centroids[f]);
    const Eigen::Vector3f r = unscaled.Restore(o.colour, t);
    if (!r.allFinite()) continue;
    observed.push_back(o.colour.sum());
    restored.push_back(r.sum());
  }
  if (observed.empty()) return 1;
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double r = median(restored);
  return r > 0 ? median(observed) / r : 1;
}

}  // namespace benthic
