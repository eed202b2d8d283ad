// The accuracy of a sparse model's cameras against benthic-synth's ground truth, as one row of
// benchmarks/sfm/RESULTS.md:
//
//   bench_sfm SPARSE_DIR SURVEY_DIR [--per-camera | --mono]
//
// prints "registered | trajectory m | rigid RMSE mm | % of trajectory | similarity RMSE mm |
// similarity scale": the cameras (left and right images) matched to gt/poses.txt by name, the
// camera-centre RMSE after a rigid fit (scale 1) and after a similarity fit, and the length of
// the true left-camera path. --per-camera also prints, on stderr, each camera's centre error
// after the similarity fit (mm), in frame order: where along the survey the error is. --mono
// takes every image of the model as a left camera (a mono project made from left/ alone names
// its images without the folder).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <tuple>
#include <vector>

#include "benthic/camera/calibration.h"
#include "benthic/eval/coarse_alignment.h"
#include "benthic/eval/poses.h"

int main(int argc, char** argv) {
  const bool per_camera = argc == 4 && std::string(argv[3]) == "--per-camera";
  const bool mono = argc == 4 && std::string(argv[3]) == "--mono";
  if (argc != 3 && !per_camera && !mono) {
    std::fprintf(stderr, "usage: bench_sfm SPARSE_DIR SURVEY_DIR [--per-camera | --mono]\n");
    return 2;
  }
  try {
    const std::string sparse = argv[1], survey = argv[2];
    const auto truth = benthic::ReadGroundTruthPoses(survey + "/gt/poses.txt");
    const auto rig = benthic::ReadStereoCalibration({survey + "/gt/true_calibration.yaml"}, "m");
    auto images = benthic::ReadColmapImages(sparse + "/images.txt");
    if (mono) {
      for (auto& image : images) image.name = "left/" + image.name;
    }
    const auto pairs = benthic::MatchPoses(images, truth, rig.right_from_left);
    double length = 0;
    for (auto it = truth.begin(); std::next(it) != truth.end(); ++it) {
      length += (benthic::CameraCentre(std::next(it)->second) - benthic::CameraCentre(it->second)).norm();
    }
    const double rigid = benthic::ComparePoses(pairs, benthic::FitCameraCentres(pairs, false)).position_rmse;
    const benthic::Sim3d sim = benthic::FitCameraCentres(pairs, true);
    const double similar = benthic::ComparePoses(pairs, sim).position_rmse;
    if (per_camera) {
      std::vector<const benthic::PosePair*> order;
      for (const benthic::PosePair& p : pairs) order.push_back(&p);
      std::sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
        return std::tie(a->frame, a->name) < std::tie(b->frame, b->name);
      });
      for (const benthic::PosePair* p : order) {
        const Eigen::Vector3d error = sim * benthic::CameraCentre(p->model_cam_from_world) -
                                      benthic::CameraCentre(p->gt_cam_from_world);
        std::fprintf(stderr, "%d %s %.3f\n", p->frame, p->name.c_str(), 1000 * error.norm());
      }
    }
    std::printf("%zu | %.3f | %.2f | %.3f %% | %.2f | %.5f\n", pairs.size(), length, 1000 * rigid,
                100 * rigid / length, 1000 * similar, sim.scale);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sfm: %s\n", e.what());
    return 2;
  }
}
