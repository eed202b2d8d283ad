#include "benthic/eval/coarse_alignment.h"

#include <Eigen/Geometry>
#include <fstream>
#include <sstream>

#include "benthic/core/error.h"

namespace benthic {

// The camera centres span a plane when their second singular value is at least this fraction
// of the first; then Umeyama's fit of the centres alone fixes the rotation.
constexpr double kSpreadForUmeyama = 0.05;

Sim3d ReadTransformFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot be read (--init FILE.txt: a 4x4 matrix)");
  std::vector<double> values;
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      try {
        std::size_t used = 0;
        values.push_back(std::stod(word, &used));
        if (used != word.size()) throw std::invalid_argument(word);
      } catch (const std::exception&) {
        throw BadInput(path + ": '" + word + "' is not a number (--init FILE.txt holds the 16 "
                       "numbers of a row-major 4x4 gt_from_model matrix)");
      }
    }
  }
  if (values.size() != 16) {
    throw BadInput(path + ": holds " + std::to_string(values.size()) +
                   " numbers; a 4x4 matrix needs 16 (row-major gt_from_model)");
  }
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = values[i];
  return SimFromMatrix(m, path);
}

namespace {

// gt_from_model's rotation from the camera orientations: R_cam_from_model = R_cam_from_gt *
// R_gt_from_model for every camera, so R_gt_from_model is the chordal mean of
// R_cam_from_gt^T R_cam_from_model (projected onto a rotation by SVD).
Eigen::Matrix3d RotationFromOrientations(const std::vector<PosePair>& pairs) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const PosePair& p : pairs) {
    sum += p.gt_cam_from_world.rotation.toRotationMatrix().transpose() *
           p.model_cam_from_world.rotation.toRotationMatrix();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
    flip(2, 2) = -1;
    r = svd.matrixU() * flip * svd.matrixV().transpose();
  }
  return r;
}

}  // namespace

Sim3d FitCameraCentres(const std::vector<PosePair>& pairs, bool free_scale) {
  if (pairs.size() < 2) {
    throw BadInput("--init poses: only " + std::to_string(pairs.size()) +
                   " model image(s) match a ground-truth frame; at least 2 are needed (left images "
                   "named by their frame number, e.g. left/0007.png)");
  }
  Eigen::Matrix3Xd model(3, pairs.size()), gt(3, pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    model.col(i) = CameraCentre(pairs[i].model_cam_from_world);
    gt.col(i) = CameraCentre(pairs[i].gt_cam_from_world);
  }
  const Eigen::Vector3d model_mean = model.rowwise().mean(), gt_mean = gt.rowwise().mean();
  const Eigen::Matrix3Xd centred = model.colwise() - model_mean;
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
  if (!(spread(0) > 0)) {
    throw BadInput("--init poses: the model's matched cameras are all in one place; a "
                   "similarity cannot be fitted to their centres");
  }
  if (pairs.size() >= 3 && spread(1) > kSpreadForUmeyama * spread(0)) {
    return SimFromMatrix(Eigen::umeyama(model, gt, free_scale), "the camera-centre fit");
  }
  // Nearly collinear centres (a straight transect) leave the roll about the line free: take the
  // rotation from the orientations, then scale and translation from the centres.
  Sim3d fit;
  fit.rotation = RotationFromOrientations(pairs);
  const Eigen::Matrix3Xd gt_centred = gt.colwise() - gt_mean;
  if (free_scale) {
    fit.scale = (gt_centred.cwiseProduct(fit.rotation * centred)).sum() / centred.squaredNorm();
    if (!(fit.scale > 0)) {
      throw BadInput("--init poses: the camera centres give a non-positive scale; do the "
                     "model's images match the ground-truth frames?");
    }
  }
  fit.translation = gt_mean - fit.scale * (fit.rotation * model_mean);
  return fit;
}

}  // namespace benthic
