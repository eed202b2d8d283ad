// The one translation unit that includes Open3D: FPFH features and RANSAC over their matches.
#include "benthic/eval/global_registration.h"

#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/CorrespondenceChecker.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/utility/Random.h>

#include "benthic/core/error.h"

namespace benthic {
namespace {

namespace reg = open3d::pipelines::registration;
using open3d::geometry::PointCloud;

// Voxel-downsampled points with normals and FPFH features (radii after Open3D's tutorial:
// normals from 2 voxels, features from 5).
std::shared_ptr<PointCloud> Prepare(const std::vector<Eigen::Vector3d>& points, double voxel,
                                    std::shared_ptr<reg::Feature>& features) {
  PointCloud cloud(points);
  std::shared_ptr<PointCloud> down = cloud.VoxelDownSample(voxel);
  down->EstimateNormals(open3d::geometry::KDTreeSearchParamHybrid(2 * voxel, 30));
  features = reg::ComputeFPFHFeature(*down, open3d::geometry::KDTreeSearchParamHybrid(5 * voxel, 100));
  return down;
}

double DiagonalOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

}  // namespace

GlobalRegistrationResult RegisterGlobally(const std::vector<Eigen::Vector3d>& model_points,
                                          const std::vector<Eigen::Vector3d>& gt_points,
                                          const GlobalRegistrationOptions& options) {
  GlobalRegistrationResult result;
  result.voxel = options.voxel > 0 ? options.voxel : DiagonalOf(gt_points) / 100;
  open3d::utility::random::Seed(static_cast<int>(options.seed % 2147483647));
  std::shared_ptr<reg::Feature> model_features, gt_features;
  const auto model = Prepare(model_points, result.voxel, model_features);
  const auto gt = Prepare(gt_points, result.voxel, gt_features);
  const double distance = 1.5 * result.voxel;
  const reg::CorrespondenceCheckerBasedOnEdgeLength edge_length(0.9);
  const reg::CorrespondenceCheckerBasedOnDistance close(distance);
  const reg::RegistrationResult ransac = reg::RegistrationRANSACBasedOnFeatureMatching(
      *model, *gt, *model_features, *gt_features, /*mutual_filter=*/true, distance,
      reg::TransformationEstimationPointToPoint(false), 3, {edge_length, close},
      reg::RANSACConvergenceCriteria(options.max_iterations, 0.999));
  if (ransac.correspondence_set_.size() < 3 || ransac.fitness_ <= 0) {
    throw BadInput("--init global: feature matching found no alignment between the model and "
                   "the ground truth (no overlap, or a model far from metric scale: use --init "
                   "poses or a FILE.txt)");
  }
  result.gt_from_model = SimFromMatrix(ransac.transformation_, "the global registration");
  result.fitness = ransac.fitness_;
  result.inlier_rmse = ransac.inlier_rmse_;
  return result;
}

}  // namespace benthic
