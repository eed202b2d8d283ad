// Scale bars measured in a model and the scale they give (sfm/scale_bars.h); the file's reader
// is scale_bars_file.cc.
#include "benthic/sfm/scale_bars.h"

#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "benthic/core/logging.h"
#include "benthic/sfm/triangulation.h"

namespace benthic {
namespace {

constexpr int kGaussNewtonIterations = 20;
constexpr double kJacobianStepM = 1e-7;
constexpr double kDisagreement = 3;  // residuals beyond this many expected errors are named

struct EndFit {
  Eigen::Vector3d xyz{0, 0, 0};
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // from sigma_px
  int images = 0;
  double rms_px = 0;
};

// The registered images an end was observed in, with their cameras.
struct EndViews {
  std::vector<const ModelImage*> images;
  std::vector<Eigen::Vector2d> pixels;
};

EndViews ViewsOf(const Reconstruction& model, const std::map<std::string, ImageId>& by_name,
                 const std::vector<ScaleBarObservation>& observations) {
  EndViews views;
  for (const ScaleBarObservation& o : observations) {
    const auto found = by_name.find(o.image);
    if (found == by_name.end()) continue;  // in the project, not registered in this model
    views.images.push_back(&model.images.at(found->second));
    views.pixels.push_back(o.pixel);
  }
  return views;
}

Eigen::VectorXd Residuals(const Reconstruction& model, const EndViews& views,
                          const Eigen::Vector3d& xyz) {
  Eigen::VectorXd r(2 * views.images.size());
  for (std::size_t i = 0; i < views.images.size(); ++i) {
    const ModelImage& image = *views.images[i];
    r.segment<2>(2 * i) = ImageFromCamera(model.cameras.at(image.camera_id),
                                          image.cam_from_world * xyz) - views.pixels[i];
  }
  return r;
}

Eigen::MatrixXd Jacobian(const Reconstruction& model, const EndViews& views,
                         const Eigen::Vector3d& xyz) {
  Eigen::MatrixXd J(2 * views.images.size(), 3);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[k] = kJacobianStepM;
    J.col(k) = (Residuals(model, views, xyz + step) - Residuals(model, views, xyz - step)) /
               (2 * kJacobianStepM);
  }
  return J;
}

// The linear estimate, then Gauss-Newton on the reprojection error in pixels.
std::optional<EndFit> TriangulateEnd(const Reconstruction& model, const EndViews& views,
                                     double sigma_px) {
  if (views.images.size() < 2) return std::nullopt;
  std::vector<Rigid3d> poses;
  std::vector<Eigen::Vector3d> rays;
  for (std::size_t i = 0; i < views.images.size(); ++i) {
    poses.push_back(views.images[i]->cam_from_world);
    rays.push_back(CameraRayFromImage(model.cameras.at(views.images[i]->camera_id), views.pixels[i]));
  }
  const std::optional<Eigen::Vector3d> start = TriangulateRays(poses, rays);
  if (!start) return std::nullopt;
  EndFit fit;
  fit.xyz = *start;
  for (int it = 0; it < kGaussNewtonIterations; ++it) {
    const Eigen::MatrixXd J = Jacobian(model, views, fit.xyz);
    const Eigen::Vector3d step = (J.transpose() * J).ldlt().solve(-J.transpose() * Residuals(model, views, fit.xyz));
    if (!step.allFinite()) return std::nullopt;
    fit.xyz += step;
    if (step.norm() < 1e-13 * std::max(1.0, fit.xyz.norm())) break;
  }
  const Eigen::MatrixXd J = Jacobian(model, views, fit.xyz);
  fit.covariance = sigma_px * sigma_px * (J.transpose() * J).inverse();
  fit.images = static_cast<int>(views.images.size());
  fit.rms_px = std::sqrt(Residuals(model, views, fit.xyz).squaredNorm() / views.images.size());
  if (!fit.covariance.allFinite()) return std::nullopt;
  return fit;
}

// The bar's length in the model and the variance of that length; measured = false when an end
// cannot be triangulated.
BarMeasurement Measure(const Reconstruction& model, const std::map<std::string, ImageId>& by_name,
                       const ScaleBar& bar, double sigma_px, double* length_variance) {
  BarMeasurement m;
  m.id = bar.id;
  m.true_m = bar.length_m;
  std::array<std::optional<EndFit>, 2> ends;
  for (int e = 0; e < 2; ++e) {
    const EndViews views = ViewsOf(model, by_name, bar.ends[e]);
    m.images[e] = static_cast<int>(views.images.size());
    ends[e] = TriangulateEnd(model, views, sigma_px);
    if (ends[e]) m.rms_px[e] = ends[e]->rms_px;
  }
  if (!ends[0] || !ends[1]) return m;
  const Eigen::Vector3d d = ends[1]->xyz - ends[0]->xyz;
  m.measured = d.norm() > 0;
  m.measured_m = d.norm();
  if (m.measured) {
    const Eigen::Vector3d u = d / m.measured_m;
    *length_variance = u.dot((ends[0]->covariance + ends[1]->covariance) * u);
  }
  return m;
}

}  // namespace

ScaleFit FitScaleBars(const Reconstruction& model, const ScaleBars& file) {
  std::map<std::string, ImageId> by_name;
  for (const auto& [id, image] : model.images) by_name[image.name] = id;
  ScaleFit fit;
  std::vector<double> variance(file.bars.size(), 0.0);
  double mt = 0, mm = 0;
  for (std::size_t i = 0; i < file.bars.size(); ++i) {
    fit.bars.push_back(Measure(model, by_name, file.bars[i], file.sigma_px, &variance[i]));
    const BarMeasurement& m = fit.bars.back();
    if (!m.measured) continue;
    ++fit.bars_used;
    mt += m.measured_m * m.true_m;
    mm += m.measured_m * m.measured_m;
  }
  if (fit.bars_used == 0) {
    throw std::runtime_error(file.path + ": no scale bar could be measured in the model: each "
                             "end needs two of its images registered");
  }
  fit.scale = mt / mm;  // unweighted, then weighted by the expected errors at that scale
  for (int round = 0; round < 2; ++round) {
    double wmt = 0, wmm = 0;
    for (std::size_t i = 0; i < fit.bars.size(); ++i) {
      BarMeasurement& m = fit.bars[i];
      if (!m.measured) continue;
      const double sigma_t = file.bars[i].sigma_m;
      m.expected_error_m = std::max(1e-15, std::sqrt(fit.scale * fit.scale * variance[i] + sigma_t * sigma_t));
      const double w = 1 / (m.expected_error_m * m.expected_error_m);
      wmt += w * m.measured_m * m.true_m;
      wmm += w * m.measured_m * m.measured_m;
    }
    fit.scale = wmt / wmm;
    fit.scale_sigma = 1 / std::sqrt(wmm);
  }
  for (BarMeasurement& m : fit.bars) {
    if (!m.measured) continue;
    m.residual_m = fit.scale * m.measured_m - m.true_m;
    m.disagrees = fit.bars_used >= 2 && std::abs(m.residual_m) > kDisagreement * m.expected_error_m;
  }
  return fit;
}

void ScaleModel(double scale, Reconstruction* model) {
  for (auto& [id, point] : model->points) point.xyz *= scale;
  for (auto& [id, image] : model->images) image.cam_from_world.translation *= scale;
  for (auto& [id, frame] : model->frames) frame.rig_from_world.translation *= scale;
  for (auto& [id, rig] : model->rigs) rig.right_from_left.translation *= scale;
}

void LogScaleFit(const ScaleFit& fit, const std::string& path) {
  for (const BarMeasurement& m : fit.bars) {
    if (!m.measured) {
      spdlog::warn("sfm: scale bar {} ({}) left out: its ends are seen in {} and {} registered "
                   "images; each needs two", m.id, path, m.images[0], m.images[1]);
      continue;
    }
    spdlog::info("sfm: scale bar {}: {:.6f} in the model, {:.6f} m scaled, {:.6f} m true "
                 "(residual {:+.3f} mm, expected {:.3f} mm; ends from {} and {} images, {:.2f} and "
                 "{:.2f} px rms)", m.id, m.measured_m, fit.scale * m.measured_m, m.true_m,
                 1e3 * m.residual_m, 1e3 * m.expected_error_m, m.images[0], m.images[1],
                 m.rms_px[0], m.rms_px[1]);
    if (m.disagrees) {
      spdlog::warn("sfm: scale bar {} disagrees with the others: its residual {:+.3f} mm is "
                   "beyond {} times its expected error {:.3f} mm (a wrong length, a mis-marked "
                   "end, or sigma_px too small in {})", m.id, 1e3 * m.residual_m, kDisagreement,
                   1e3 * m.expected_error_m, path);
    }
  }
  spdlog::info("sfm: scale bars: the model scaled by {:.6f} (± {:.6f}) from {} bar(s)", fit.scale,
               fit.scale_sigma, fit.bars_used);
}

std::string ScaleFitJson(const ScaleFit& fit, const std::string& path) {
  nlohmann::json j;
  j["file"] = path;
  j["scale"] = fit.scale;
  j["scale_sigma"] = fit.scale_sigma;
  j["bars_used"] = fit.bars_used;
  j["bars"] = nlohmann::json::array();
  for (const BarMeasurement& m : fit.bars) {
    nlohmann::json b;
    b["id"] = m.id;
    b["true_m"] = m.true_m;
    b["measured"] = m.measured;
    b["images_a"] = m.images[0];
    b["images_b"] = m.images[1];
    if (m.measured) {
      b["model_length"] = m.measured_m;
      b["scaled_m"] = fit.scale * m.measured_m;
      b["residual_m"] = m.residual_m;
      b["expected_error_m"] = m.expected_error_m;
      b["rms_px_a"] = m.rms_px[0];
      b["rms_px_b"] = m.rms_px[1];
      b["disagrees"] = m.disagrees;
    }
    j["bars"].push_back(b);
  }
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace benthic
