// The PatchMatch engine alone on a benthic-synth survey, against its true depth:
//
//   bench_patchmatch SURVEY_DIR FRAME [THREADS]
//
// Views from the ground truth, not from a reconstruction: the left and right images of frames
// FRAME - 1, FRAME and FRAME + 1, undistorted with OpenCV through gt/true_calibration.yaml (the
// same camera matrix, PINHOLE), posed by gt/poses.txt. The reference is the left image of FRAME,
// its sources its right image, then the other four; 300 seeds and the depth range (x 0.8,
// x 1.25) come from gt/depth. Prints, for the photometric pass and the geometric pass (the
// sources' photometric maps each from its own pass over the same six views), the processor
// seconds (THREADS threads, default 1) and, over the reference pixels with a true depth, the
// completeness, the median relative depth error and the share within 1 %.
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <random>
#include <string>

#include "benthic/camera/calibration.h"
#include "benthic/core/error.h"
#include "benthic/core/threads.h"
#include "benthic/image/depth_map.h"
#include "benthic/image/sampling.h"
#include "benthic/model/poses_file.h"
#include "benthic/mvs/patchmatch.h"

namespace {

using namespace benthic;

MvsView UndistortedView(const std::string& path, const Camera& camera, const Rigid3d& pose) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw BadInput("cannot read " + path);
  cv::Mat k(3, 3, CV_64F), distortion(1, 8, CV_64F), out;
  const Eigen::Matrix3d matrix = OpenCvCameraMatrix(camera);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) k.at<double>(r, c) = matrix(r, c);
  }
  const std::vector<double> d = OpenCvDistortion(camera);
  for (int i = 0; i < 8; ++i) distortion.at<double>(0, i) = d[i];
  cv::undistort(image, out, k, distortion, k);
  MvsView view;
  view.camera.model = CameraModel::kPinhole;
  view.camera.width = view.width = image.cols;
  view.camera.height = view.height = image.rows;
  view.camera.params = {camera.Fx(), camera.Fy(), camera.Cx(), camera.Cy()};
  view.cam_from_world = pose;
  view.name = path;
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) view.grey.push_back(out.at<unsigned char>(y, x) / 255.f);
  }
  return view;
}

// Completeness, median relative error and the share within 1 %, against the true depth (of the
// distorted left image: each pixel's ray is projected into it).
void Report(const char* pass, double seconds, const DepthMap& map, const MvsView& view,
            const Camera& distorted, const DepthMap& truth) {
  std::vector<double> errors;
  int counted = 0, within = 0;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const Eigen::Vector3d ray((x + 0.5 - view.camera.Cx()) / view.camera.Fx(),
                                (y + 0.5 - view.camera.Cy()) / view.camera.Fy(), 1);
      const double t = SampleOrNan(GridOf(truth), ImageFromCamera(distorted, ray));
      if (std::isnan(t)) continue;
      ++counted;
      const float d = map.depth[static_cast<std::size_t>(y) * map.width + x];
      if (std::isnan(d)) continue;
      errors.push_back(std::abs(d - t) / t);
      within += errors.back() <= 0.01;
    }
  }
  std::sort(errors.begin(), errors.end());
  std::printf("%s: %.2f CPU-s, completeness %.4f, median error %.4f %%, within 1 %% %.4f\n", pass,
              seconds, static_cast<double>(errors.size()) / std::max(1, counted),
              errors.empty() ? NAN : 100 * errors[errors.size() / 2],
              static_cast<double>(within) / std::max<std::size_t>(1, errors.size()));
}

// Sparse points and the depth range from the true depth of the reference.
void SeedFromTruth(const DepthMap& truth, const Camera& left, const Rigid3d& pose,
                   PatchMatchProblem* p) {
  std::mt19937 rng(3);
  double low = 1e30, high = 0;
  for (int k = 0; k < 2000; ++k) {
    const int x = static_cast<int>(rng() % truth.width);
    const int y = static_cast<int>(rng() % truth.height);
    const float d = truth.depth[static_cast<std::size_t>(y) * truth.width + x];
    if (!(d > 0)) continue;
    const Eigen::Vector3d ray = CameraRayFromImage(left, Eigen::Vector2d(x + 0.5, y + 0.5));
    if (p->seeds.size() < 300) p->seeds.push_back(pose.Inverse() * (d * ray));
    low = std::min<double>(low, d);
    high = std::max<double>(high, d);
  }
  p->depth_min = static_cast<float>(0.8 * low);
  p->depth_max = static_cast<float>(1.25 * high);
}

double Seconds(std::clock_t start) { return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC; }

void Run(const std::string& dir, int frame) {
  const StereoRig rig = ReadStereoCalibration({dir + "/gt/true_calibration.yaml"}, "m");
  const std::vector<Rigid3d> poses = ReadSynthPoses(dir + "/gt/poses.txt");
  if (frame < 1 || frame + 1 >= static_cast<int>(poses.size())) {
    throw BadInput("FRAME " + std::to_string(frame) + " needs a frame on either side");
  }
  std::vector<MvsView> views;  // left f, right f, left f - 1, right f - 1, left f + 1, right f + 1
  char name[32];
  for (const int f : {frame, frame - 1, frame + 1}) {
    std::snprintf(name, sizeof name, "%04d.png", f);
    views.push_back(UndistortedView(dir + "/left/" + name, rig.left, poses[f]));
    views.push_back(
        UndistortedView(dir + "/right/" + name, rig.right, rig.right_from_left * poses[f]));
  }
  std::snprintf(name, sizeof name, "%04d.tif", frame);
  const DepthMap truth = ReadDepthImage(dir + "/gt/depth/" + name);
  PatchMatchProblem p;
  SeedFromTruth(truth, rig.left, poses[frame], &p);
  const auto wire = [&](int reference) {  // the rig partner first
    p.reference = &views[reference];
    p.sources = {&views[reference ^ 1]};
    for (int v = 0; v < 6; ++v) {
      if (v != reference && v != (reference ^ 1)) p.sources.push_back(&views[v]);
    }
  };
  const PatchMatchOptions o;
  std::vector<DepthMap> maps(6);
  for (int v = 5; v >= 0; --v) {
    wire(v);
    const std::clock_t start = std::clock();
    maps[v] = EstimatePatchMatch(p, o);
    if (v == 0) Report("photometric", Seconds(start), maps[0], views[0], rig.left, truth);
  }
  std::vector<const DepthMap*> sources;
  for (const MvsView* s : p.sources) sources.push_back(&maps[s - views.data()]);
  const std::clock_t start = std::clock();
  const DepthMap geometric = RefineGeometric(p, maps[0], sources, o);
  Report("geometric", Seconds(start), geometric, views[0], rig.left, truth);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: bench_patchmatch SURVEY_DIR FRAME [THREADS]\n");
    return 2;
  }
  try {
    const benthic::ThreadLimit limit(argc == 4 ? std::atoi(argv[3]) : 1);
    Run(argv[1], std::atoi(argv[2]));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_patchmatch: %s\n", e.what());
    return 1;
  }
}
