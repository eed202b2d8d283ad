#include "benthic/eval/coarse_alignment.h"

#include <Eigen/Geometry>
#include <fstream>
#include <sstream>

#include "benthic/core/error.h"

namespace benthic {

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

Sim3d FitCameraCentres(const std::vector<PosePair>& pairs, bool free_scale) {
  if (pairs.size() < 3) {
    throw BadInput("--init poses: only " + std::to_string(pairs.size()) +
                   " model images match a ground-truth frame; at least 3 are needed (left images "
                   "named by their frame number, e.g. left/0007.png)");
  }
  Eigen::Matrix3Xd model(3, pairs.size()), gt(3, pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    model.col(i) = CameraCentre(pairs[i].model_cam_from_world);
    gt.col(i) = CameraCentre(pairs[i].gt_cam_from_world);
  }
  const Eigen::Matrix3Xd centred = model.colwise() - model.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  const Eigen::Vector3d spread = svd.singularValues();
  if (spread(0) <= 0 || spread(1) < 1e-6 * spread(0)) {
    throw BadInput("--init poses: the model's camera centres are (nearly) collinear or all in "
                   "one place; a similarity cannot be fitted to them");
  }
  const Eigen::Matrix4d m = Eigen::umeyama(model, gt, free_scale);
  return SimFromMatrix(m, "the camera-centre fit");
}

}  // namespace benthic
