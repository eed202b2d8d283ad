// Accuracy of benthic-match's stereo matches against ground truth (benchmarks/matching/run.sh).
//
//   bench_stereo synth PROJECT SURVEY
//       a benthic-synth survey matched in PROJECT: the fraction of each frame's stereo matches
//       whose depth is within 3 sigma of gt/depth (sigma = z^2 0.5 px / (f b)), triangulated
//       with the calibration the pipeline was given and with the true one; and the same for
//       plain matching of the same features (ratio test and cross check through FLANN, then a
//       RANSAC fundamental matrix by OpenCV's USAC)
//   bench_stereo bias PROJECT SURVEY
//       the systematic part of the verified matches' error: each match of a left image (whose
//       gt/depth is known) is lifted to 3D with the true depth and moved into the other image
//       with the true poses (gt/poses.txt) and calibration; the mean of (keypoint - that
//       prediction) in pixels, and its component along the true image motion as a fraction of
//       it (a flow bias of -0.001: the matches show 0.1 % less motion than there was), for stereo
//       pairs and for pairs across frames by frame gap
//   bench_stereo middlebury PROJECT GT_DISPARITY SCALE|auto
//       a rectified pair matched in PROJECT: the fraction of matches whose disparity is within
//       1 px of the ground truth (GT value x SCALE; auto: the median ratio of the matches'
//       disparities to the GT values, printed); 0 in the GT means unknown
#include <opencv2/calib3d.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "benthic/camera/calibration.h"
#include "benthic/camera/rig.h"
#include "benthic/core/project.h"
#include "benthic/eval/poses.h"
#include "benthic/image/image.h"
#include "benthic/matching/descriptor_matcher.h"
#include "benthic/matching/stereo_check.h"

namespace fs = std::filesystem;
using namespace benthic;

namespace {

std::map<ImageId, std::string> Names(const Database& db) {
  std::map<ImageId, std::string> names;
  for (const auto& image : db.ReadImages()) names[image.image_id] = image.name;
  return names;
}

// Plain matching of one frame: ratio test + cross check, then USAC's fundamental matrix.
FeatureMatches PlainMatches(const Keypoints& lk, const Descriptors& ld, const Keypoints& rk,
                            const Descriptors& rd) {
  const DescriptorIndex a(ld, 4, 1), b(rd, 4, 2);
  const FeatureMatches raw = MatchDescriptors(a, b, DescriptorMatchOptions{});
  if (raw.size() < 8) return {};
  std::vector<cv::Point2f> pa, pb;
  for (const auto& [i, j] : raw) {
    pa.emplace_back(lk.data[i * lk.cols], lk.data[i * lk.cols + 1]);
    pb.emplace_back(rk.data[j * rk.cols], rk.data[j * rk.cols + 1]);
  }
  cv::Mat mask;
  cv::findFundamentalMat(pa, pb, cv::USAC_ACCURATE, 1.0, 0.999, 10000, mask);
  FeatureMatches out;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (!mask.empty() && mask.at<unsigned char>(static_cast<int>(k))) out.push_back(raw[k]);
  }
  return out;
}

void Add(StereoCheck& total, const StereoCheck& c) {
  total.matches += c.matches;
  total.within += c.within;
  total.no_ground_truth += c.no_ground_truth;
}

int Synth(const std::string& project_dir, const std::string& survey) {
  Project project = Project::Open(project_dir);
  const Database& db = project.Db();
  const StereoGeometry given(ReadStereoRigs(db).begin()->second);
  const StereoGeometry truth(ReadStereoCalibration({survey + "/gt/true_calibration.yaml"}, "m"));
  const auto names = Names(db);
  StereoCheck epipolar_given, epipolar_true, plain_given, plain_true;
  double depth_sum = 0;
  int frames = 0;
  for (const auto& frame : db.ReadFrames()) {
    const auto geometry = db.ReadTwoViewGeometry(frame.left_image_id, frame.right_image_id);
    if (!geometry) continue;
    const std::string stem = fs::path(names.at(frame.left_image_id)).stem().string();
    const Image depth = ReadImage(survey + "/gt/depth/" + stem + ".tif");
    const DepthMap map{depth.Width(), depth.Height(), depth.Pixels()};
    std::vector<float> finite;
    for (float d : map.depth) {
      if (std::isfinite(d)) finite.push_back(d);
    }
    if (!finite.empty()) {
      std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
      depth_sum += finite[finite.size() / 2];
      ++frames;
    }
    const Keypoints lk = *db.ReadKeypoints(frame.left_image_id);
    const Keypoints rk = *db.ReadKeypoints(frame.right_image_id);
    const FeatureMatches plain = PlainMatches(lk, *db.ReadDescriptors(frame.left_image_id), rk,
                                              *db.ReadDescriptors(frame.right_image_id));
    Add(epipolar_given, CheckStereoMatches(given, lk, rk, geometry->inliers, map));
    Add(epipolar_true, CheckStereoMatches(truth, lk, rk, geometry->inliers, map));
    Add(plain_given, CheckStereoMatches(given, lk, rk, plain, map));
    Add(plain_true, CheckStereoMatches(truth, lk, rk, plain, map));
  }
  const double z = frames > 0 ? depth_sum / frames : 0;
  const double f = truth.FocalPx(), b = truth.BaselineM();
  std::printf("survey %s: f = %.1f px, b = %.4f m, median depth %.3f m: sigma = %.2f mm, 3 sigma = "
              "%.2f mm\n",
              survey.c_str(), f, b, z, 1e3 * z * z * 0.5 / (f * b), 3e3 * z * z * 0.5 / (f * b));
  std::printf("| matching | matches kept | within 3 sigma (given calibration) | within 3 sigma (true calibration) |\n");
  std::printf("|---|---|---|---|\n");
  std::printf("| epipolar band (benthic-match) | %d | %.2f %% | %.2f %% |\n", epipolar_given.matches,
              100 * epipolar_given.Fraction(), 100 * epipolar_true.Fraction());
  std::printf("| ratio test + RANSAC F | %d | %.2f %% | %.2f %% |\n", plain_given.matches,
              100 * plain_given.Fraction(), 100 * plain_true.Fraction());
  return 0;
}

// Sums of match residuals r against the ground truth and of the true motions f.
struct Bias {
  long matches = 0;
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();
  double along = 0, motion = 0;  // sums of r . f and f . f
  void Add(const Eigen::Vector2d& r, const Eigen::Vector2d& f) {
    ++matches;
    residual += r;
    along += r.dot(f);
    motion += f.dot(f);
  }
};

int MatchBias(const std::string& project_dir, const std::string& survey) {
  Project project = Project::Open(project_dir);
  const Database& db = project.Db();
  const StereoRig truth = ReadStereoCalibration({survey + "/gt/true_calibration.yaml"}, "m");
  // Each image's true pose, by its name (eval/poses.h's rule: the frame is the name's last number).
  std::vector<NamedPose> named;
  std::map<std::string, ImageId> id_of;
  for (const auto& image : db.ReadImages()) {
    named.push_back({image.name, Rigid3d()});
    id_of.emplace(image.name, image.image_id);
  }
  std::map<ImageId, PosePair> pose_of;
  for (PosePair& p : MatchPoses(named, ReadGroundTruthPoses(survey + "/gt/poses.txt"),
                                truth.right_from_left)) {
    pose_of.emplace(id_of.at(p.name), std::move(p));
  }
  const auto is_left = [](const PosePair& p) { return p.name.find("left") != std::string::npos; };
  std::map<int, DepthMap> depths;  // by frame
  const auto depth_of = [&](const PosePair& p) -> const DepthMap& {
    auto found = depths.find(p.frame);
    if (found == depths.end()) {
      const Image depth = ReadImage(survey + "/gt/depth/" + fs::path(p.name).stem().string() + ".tif");
      found = depths.emplace(p.frame, DepthMap{depth.Width(), depth.Height(), depth.Pixels()}).first;
    }
    return found->second;
  };
  constexpr int kGaps = 6;  // frame gaps 1 .. 5, and 6 or more
  Bias stereo, left_left[kGaps + 1], left_right[kGaps + 1];
  for (const std::int64_t pair : db.ReadTwoViewGeometryPairIds()) {
    auto [a, b] = ImageIdsFromPairId(pair);
    if (!pose_of.count(a) || !pose_of.count(b)) continue;
    bool swapped = false;
    if (!is_left(pose_of.at(a))) {
      if (!is_left(pose_of.at(b))) continue;
      std::swap(a, b);
      swapped = true;
    }
    const auto geometry = db.ReadTwoViewGeometry(a, b);
    if (!geometry) continue;
    const PosePair& pa = pose_of.at(a);
    const PosePair& pb = pose_of.at(b);
    const Camera& camera_b = is_left(pb) ? truth.left : truth.right;
    const Rigid3d b_from_a = pb.gt_cam_from_world * pa.gt_cam_from_world.Inverse();
    const DepthMap& depth = depth_of(pa);
    const Keypoints ka = *db.ReadKeypoints(a), kb = *db.ReadKeypoints(b);
    const int gap = std::min(std::abs(pa.frame - pb.frame), kGaps);
    Bias& bias = gap == 0 ? stereo : is_left(pb) ? left_left[gap] : left_right[gap];
    for (auto [i, j] : geometry->inliers) {
      if (swapped) std::swap(i, j);
      const Eigen::Vector2d xa(ka.data[i * ka.cols], ka.data[i * ka.cols + 1]);
      const Eigen::Vector2d xb(kb.data[j * kb.cols], kb.data[j * kb.cols + 1]);
      // Neighbouring depths more than 5 mm apart: an edge, where the depth is ambiguous.
      const double z = BilinearDepth(depth, xa.x(), xa.y(), 0.005);
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d in_b = b_from_a * (CameraRayFromImage(truth.left, xa) * z);
      if (!(in_b.z() > 0)) continue;
      const Eigen::Vector2d predicted = ImageFromCamera(camera_b, in_b);
      const Eigen::Vector2d r = xb - predicted;
      if (!(r.norm() <= 3)) continue;  // a wrong match (or no projection), not a bias
      bias.Add(r, predicted - xa);
    }
  }
  std::printf("| pairs | frame gap | matches | mean residual x (px) | mean residual y (px) | flow bias |\n");
  std::printf("|---|---|---|---|---|---|\n");
  const auto row = [](const char* pairs, const std::string& gap, const Bias& b) {
    if (b.matches == 0) return;
    std::printf("| %s | %s | %ld | %+.4f | %+.4f | %+.5f |\n", pairs, gap.c_str(), b.matches,
                b.residual.x() / b.matches, b.residual.y() / b.matches, b.along / b.motion);
  };
  row("left-right", "0", stereo);
  for (int g = 1; g <= kGaps; ++g) {
    const std::string gap = g < kGaps ? std::to_string(g) : std::to_string(kGaps) + "+";
    row("left-left", gap, left_left[g]);
    row("left-right", gap, left_right[g]);
  }
  return 0;
}

int Middlebury(const std::string& project_dir, const std::string& gt_path, const std::string& scale_arg) {
  Project project = Project::Open(project_dir);
  const Database& db = project.Db();
  const FrameRow frame = db.ReadFrames().at(0);
  const auto geometry = db.ReadTwoViewGeometry(frame.left_image_id, frame.right_image_id);
  const Keypoints lk = *db.ReadKeypoints(frame.left_image_id);
  const Keypoints rk = *db.ReadKeypoints(frame.right_image_id);
  const Image gt = ReadImage(gt_path);
  // Integer files read as value / max (OpenImageIO); float files as they are.
  const double unit = gt.BitsPerSample() == 8 ? 255.0 : gt.BitsPerSample() == 16 ? 65535.0 : 1.0;
  std::vector<std::pair<double, double>> samples;  // (match disparity, GT value)
  for (const auto& [i, j] : geometry->inliers) {
    const double xl = lk.data[i * lk.cols], yl = lk.data[i * lk.cols + 1];
    const double xr = rk.data[j * rk.cols];
    // The pixel that holds the keypoint.
    const int x = static_cast<int>(xl), y = static_cast<int>(yl);
    const double value = unit * gt.Pixels()[(std::size_t(y) * gt.Width() + x) * gt.Channels()];
    if (value > 0) samples.emplace_back(xl - xr, value);
  }
  double scale = 0;
  if (scale_arg == "auto") {
    std::vector<double> ratios;
    for (const auto& [d, v] : samples) ratios.push_back(d / v);
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    scale = ratios[ratios.size() / 2];
  } else {
    scale = std::stod(scale_arg);
  }
  int within = 0, gross = 0;
  for (const auto& [d, v] : samples) {
    within += std::abs(d - scale * v) <= 1.0;
    gross += std::abs(d - scale * v) > 3.0;
  }
  const double n = std::max<double>(1, samples.size());
  std::printf("| %s | %zu (%zu with ground truth) | %.4f | %.2f %% | %.2f %% |\n",
              fs::path(gt_path).filename().c_str(), geometry->inliers.size(), samples.size(), scale,
              100.0 * within / n, 100.0 * gross / n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "synth" && argc == 4) return Synth(argv[2], argv[3]);
  if (mode == "bias" && argc == 4) return MatchBias(argv[2], argv[3]);
  if (mode == "middlebury" && argc == 5) return Middlebury(argv[2], argv[3], argv[4]);
  std::fprintf(stderr,
               "usage: bench_stereo synth PROJECT SURVEY\n"
               "       bench_stereo bias PROJECT SURVEY\n"
               "       bench_stereo middlebury PROJECT GT_DISPARITY SCALE|auto\n");
  return 2;
}
