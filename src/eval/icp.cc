// Robust point-to-plane ICP with an optional free scale (our own; see icp.h for the equations).
#include "benthic/eval/icp.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "benthic/core/error.h"
#include "benthic/eval/statistics.h"

namespace benthic {
namespace {

constexpr double kCauchy = 2.385;  // 95% efficiency on Gaussian residuals

struct Pairs {
  std::vector<Eigen::Vector3d> x, n;  // moved points, normals at their closest points
  std::vector<double> r;              // signed point-to-plane residuals
};

Pairs Correspond(const TriangleSurface& gt, const std::vector<Eigen::Vector3d>& points,
                 const Sim3d& gt_from_model, double max_distance) {
  std::vector<Eigen::Vector3d> moved(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) moved[i] = gt_from_model * points[i];
  const std::vector<SurfaceHit> hits = gt.Closest(moved);
  Pairs pairs;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (hits[i].distance > max_distance) continue;
    const Eigen::Vector3d& n = gt.FaceNormal(hits[i].face);
    pairs.x.push_back(moved[i]);
    pairs.n.push_back(n);
    pairs.r.push_back(n.dot(moved[i] - hits[i].point));
  }
  return pairs;
}

void CheckOverlap(const Pairs& pairs, std::size_t total, double max_distance) {
  const std::size_t needed = std::max<std::size_t>(10, total / 100);
  if (pairs.x.size() < needed) {
    throw BadInput("no overlap after alignment: only " + std::to_string(pairs.x.size()) + " of " +
                   std::to_string(total) + " model samples lie within --max-distance " +
                   std::to_string(max_distance) + " m of the ground truth (at least " +
                   std::to_string(needed) + " needed); check --init and --scale");
  }
}

// The update delta (applied as x -> delta * x) minimising the weighted linearised residuals.
Sim3d SolveUpdate(const Pairs& pairs, bool free_scale) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& x : pairs.x) centroid += x;
  centroid /= static_cast<double>(pairs.x.size());
  std::vector<double> magnitudes(pairs.r.size());
  for (std::size_t i = 0; i < pairs.r.size(); ++i) magnitudes[i] = std::abs(pairs.r[i]);
  std::nth_element(magnitudes.begin(), magnitudes.begin() + magnitudes.size() / 2,
                   magnitudes.end());
  const double sigma = std::max(1.4826 * magnitudes[magnitudes.size() / 2], 1e-12);
  const int unknowns = free_scale ? 7 : 6;
  Eigen::Matrix<double, 7, 7> normal = Eigen::Matrix<double, 7, 7>::Zero();
  Eigen::Matrix<double, 7, 1> rhs = Eigen::Matrix<double, 7, 1>::Zero();
  for (std::size_t i = 0; i < pairs.x.size(); ++i) {
    const Eigen::Vector3d d = pairs.x[i] - centroid;
    Eigen::Matrix<double, 7, 1> j;
    j << d.cross(pairs.n[i]), pairs.n[i], pairs.n[i].dot(d);
    const double u = pairs.r[i] / (kCauchy * sigma);
    const double w = 1 / (1 + u * u);
    normal += w * j * j.transpose();
    rhs -= w * pairs.r[i] * j;
  }
  const Eigen::VectorXd step =
      normal.topLeftCorner(unknowns, unknowns).ldlt().solve(rhs.head(unknowns));
  const Eigen::Vector3d omega = step.head<3>();
  Sim3d about_centroid;
  if (omega.norm() > 0) {
    about_centroid.rotation = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
  }
  about_centroid.scale = free_scale ? std::exp(step(6)) : 1.0;
  // x -> s R (x - m) + m + dt
  about_centroid.translation =
      centroid + step.segment<3>(3) - about_centroid.scale * (about_centroid.rotation * centroid);
  return about_centroid;
}

// The largest motion of a point of `pairs` under `delta`, relative to their spread.
double RelativeMotion(const Pairs& pairs, const Sim3d& delta) {
  Eigen::Vector3d lo = pairs.x.front(), hi = pairs.x.front();
  double motion = 0;
  for (const auto& x : pairs.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    motion = std::max(motion, (delta * x - x).norm());
  }
  return motion / std::max((hi - lo).norm(), 1e-12);
}

}  // namespace

IcpResult RefineAlignment(const TriangleSurface& gt, const std::vector<Eigen::Vector3d>& points,
                          const Sim3d& initial, const IcpOptions& options) {
  IcpResult result;
  result.gt_from_model = initial;
  Pairs pairs = Correspond(gt, points, initial, options.max_distance);
  CheckOverlap(pairs, points.size(), options.max_distance);
  std::optional<Progress> progress;
  if (options.progress) {
    progress.emplace(*options.progress, "eval", "icp", static_cast<std::size_t>(options.max_iterations));
  }
  for (result.iterations = 0; result.iterations < options.max_iterations;) {
    const Sim3d delta = SolveUpdate(pairs, options.free_scale);
    result.gt_from_model = delta * result.gt_from_model;
    ++result.iterations;
    if (progress) progress->Advance();
    const double motion = RelativeMotion(pairs, delta);
    pairs = Correspond(gt, points, result.gt_from_model, options.max_distance);
    CheckOverlap(pairs, points.size(), options.max_distance);
    if (motion < options.tolerance) {
      result.converged = true;
      break;
    }
  }
  result.correspondences = pairs.x.size();
  double squares = 0;
  for (double r : pairs.r) squares += r * r;
  result.rms_residual = std::sqrt(squares / static_cast<double>(pairs.r.size()));
  return result;
}

}  // namespace benthic
