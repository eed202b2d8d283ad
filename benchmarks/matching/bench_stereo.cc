// Accuracy of benthic-match's stereo matches against ground truth (benchmarks/matching/run.sh).
//
//   bench_stereo synth PROJECT SURVEY
//       a benthic-synth survey matched in PROJECT: the fraction of each frame's stereo matches
//       whose depth is within 3 sigma of gt/depth (sigma = z^2 0.5 px / (f b)), triangulated
//       with the calibration the pipeline was given and with the true one; and the same for
//       plain matching of the same features (ratio test and cross check through FLANN, then a
//       RANSAC fundamental matrix by OpenCV's USAC)
//   bench_stereo bias PROJECT SURVEY [CELLS]
//       the systematic part of the verified matches' error: each match of a left image (whose
//       gt/depth is known) is lifted to 3D with the true depth and moved into the other image
//       with the true poses (gt/poses.txt) and calibration; the mean of (keypoint - that
//       prediction) in pixels, and its component along the true image motion as a fraction of
//       it (a flow bias of -0.001: the matches show 0.1 % less motion than there was), for stereo
//       pairs and for pairs across frames by frame gap. With CELLS, also the stereo and the
//       gap-one left-left matches' mean residuals on a CELLS x CELLS grid over the left image and
//       by the left keypoint's scale
//   bench_stereo ideal PROJECT SURVEY SIGMA_PX
//       rewrites PROJECT's keypoints in place (work on a copy): each track of the verified
//       matches gets one true 3D point, and its keypoints are moved onto that point's true
//       projections plus Gaussian noise of SIGMA_PX; the matches stay. A mapper run on the
//       result has the same correspondences without the features' systematic error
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
#include "benthic/image/depth_map.h"
#include "benthic/image/image.h"
#include "benthic/matching/descriptor_matcher.h"
#include "benthic/matching/stereo_check.h"
#include "benthic/sfm/correspondences.h"
#include "benthic/sfm/tracks.h"
#include "benthic/synth/noise.h"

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
    const DepthMap map = ReadDepthImage(survey + "/gt/depth/" + stem + ".tif");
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

// A survey's ground truth for a project's images: each image's true pose (by its name,
// eval/poses.h's rule: the frame is the name's last number), camera, and its frame's depth.
struct SurveyTruth {
  StereoRig rig;
  std::map<ImageId, PosePair> pose_of;
  std::string survey;
  std::map<int, DepthMap> depths;  // by frame, read when first asked for

  SurveyTruth(const Database& db, const std::string& survey_dir)
      : rig(ReadStereoCalibration({survey_dir + "/gt/true_calibration.yaml"}, "m")),
        survey(survey_dir) {
    std::vector<NamedPose> named;
    std::map<std::string, ImageId> id_of;
    for (const auto& image : db.ReadImages()) {
      named.push_back({image.name, Rigid3d()});
      id_of.emplace(image.name, image.image_id);
    }
    for (PosePair& p : MatchPoses(named, ReadGroundTruthPoses(survey + "/gt/poses.txt"),
                                  rig.right_from_left)) {
      pose_of.emplace(id_of.at(p.name), std::move(p));
    }
  }
  static bool IsLeft(const PosePair& p) { return p.name.find("left") != std::string::npos; }
  const Camera& CameraOf(const PosePair& p) const { return IsLeft(p) ? rig.left : rig.right; }
  const DepthMap& DepthOf(const PosePair& p) {
    auto found = depths.find(p.frame);
    if (found == depths.end()) {
      const std::string path = survey + "/gt/depth/" + fs::path(p.name).stem().string() + ".tif";
      found = depths.emplace(p.frame, ReadDepthImage(path)).first;
    }
    return found->second;
  }
  // A left image's keypoint lifted with the true depth into the world; nullopt at a depth edge
  // (neighbouring depths more than `edge` metres apart, where the depth is ambiguous) or with
  // no depth.
  std::optional<Eigen::Vector3d> Lift(const PosePair& p, const Eigen::Vector2d& x, double edge) {
    const double z = BilinearDepth(DepthOf(p), x.x(), x.y(), edge);
    if (!std::isfinite(z)) return std::nullopt;
    return p.gt_cam_from_world.Inverse() * (CameraRayFromImage(rig.left, x) * z);
  }
  // A right image's keypoint lifted with its frame's left depth map (only left images have
  // one): the point t along its ray whose depth in the left camera is the map's depth where it
  // projects, by Newton steps on t; nullopt where that does not settle to 1e-6 m.
  std::optional<Eigen::Vector3d> LiftRight(const PosePair& p, const Eigen::Vector2d& x,
                                           double edge) {
    const Rigid3d left_from_right = rig.right_from_left.Inverse();
    const Eigen::Vector3d origin = left_from_right.translation;
    const Eigen::Vector3d direction = left_from_right.rotation * CameraRayFromImage(rig.right, x);
    const DepthMap& map = DepthOf(p);
    double t = BilinearDepth(map, x.x(), x.y(), edge);  // the left depth at the same pixel
    for (int step = 0; step < 20 && std::isfinite(t); ++step) {
      const Eigen::Vector3d in_left = origin + t * direction;
      const Eigen::Vector2d u = ImageFromCamera(rig.left, in_left);
      const double error = BilinearDepth(map, u.x(), u.y(), edge) - in_left.z();
      if (std::abs(error) < 1e-6) {
        return p.gt_cam_from_world.Inverse() * (rig.right_from_left * in_left);
      }
      t += error / direction.z();
    }
    return std::nullopt;
  }
};

Eigen::Vector2d KeypointAt(const Keypoints& k, std::size_t i) {
  return {k.data[i * k.cols], k.data[i * k.cols + 1]};
}

// Where the bias is: the mean residuals of one class of matches by the position of their left
// keypoint on a cells x cells grid over the image, and by that keypoint's scale.
struct BiasMap {
  int cells;
  double width, height;
  std::vector<Bias> grid;
  static constexpr double kScaleBands[] = {1, 1.5, 2, 3, 4.5, 6, 12};  // px, COLMAP scale (size / 2)
  Bias by_scale[std::size(kScaleBands) + 1];
  BiasMap(int cells, const Camera& camera)
      : cells(cells), width(camera.width), height(camera.height), grid(cells * cells) {}
  void Add(const Eigen::Vector2d& at, double scale, const Eigen::Vector2d& r,
           const Eigen::Vector2d& f) {
    const int cx = std::clamp(static_cast<int>(at.x() / width * cells), 0, cells - 1);
    const int cy = std::clamp(static_cast<int>(at.y() / height * cells), 0, cells - 1);
    grid[cy * cells + cx].Add(r, f);
    int band = 0;
    while (band < static_cast<int>(std::size(kScaleBands)) && scale >= kScaleBands[band]) ++band;
    by_scale[band].Add(r, f);
  }
  void Print(const char* what) const {
    for (int axis = 0; axis < 2; ++axis) {
      std::printf("\n%s: mean residual %c (px) by the left keypoint's place, %d x %d cells\n\n", what,
                  axis == 0 ? 'x' : 'y', cells, cells);
      std::printf("|");
      for (int c = 0; c <= cells; ++c) std::printf(" |");
      std::printf("\n|");
      for (int c = 0; c <= cells; ++c) std::printf("---|");
      std::printf("\n");
      for (int y = 0; y < cells; ++y) {
        std::printf("| row %d |", y);
        for (int x = 0; x < cells; ++x) {
          const Bias& b = grid[y * cells + x];
          if (b.matches < 100) std::printf(" |");
          else std::printf(" %+.4f |", b.residual[axis] / b.matches);
        }
        std::printf("\n");
      }
    }
    std::printf("\n%s: by the left keypoint's scale\n\n", what);
    std::printf("| scale (px) | matches | mean residual x (px) | mean residual y (px) | flow bias |\n");
    std::printf("|---|---|---|---|---|\n");
    for (std::size_t band = 0; band <= std::size(kScaleBands); ++band) {
      const Bias& b = by_scale[band];
      if (b.matches == 0) continue;
      const std::string from = band == 0 ? "0" : std::to_string(kScaleBands[band - 1]);
      const std::string to = band == std::size(kScaleBands) ? "" : std::to_string(kScaleBands[band]);
      std::printf("| %.4s - %.4s | %ld | %+.4f | %+.4f | %+.5f |\n", from.c_str(), to.c_str(),
                  b.matches, b.residual.x() / b.matches, b.residual.y() / b.matches,
                  b.along / b.motion);
    }
  }
};

int MatchBias(const std::string& project_dir, const std::string& survey, int cells) {
  Project project = Project::Open(project_dir);
  const Database& db = project.Db();
  SurveyTruth truth(db, survey);
  const auto& pose_of = truth.pose_of;
  const auto is_left = SurveyTruth::IsLeft;
  constexpr int kGaps = 6;  // frame gaps 1 .. 5, and 6 or more
  Bias stereo, left_left[kGaps + 1], left_right[kGaps + 1];
  BiasMap stereo_map(cells, truth.rig.left), gap_one_map(cells, truth.rig.left);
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
    const Keypoints ka = *db.ReadKeypoints(a), kb = *db.ReadKeypoints(b);
    const int gap = std::min(std::abs(pa.frame - pb.frame), kGaps);
    Bias& bias = gap == 0 ? stereo : is_left(pb) ? left_left[gap] : left_right[gap];
    for (auto [i, j] : geometry->inliers) {
      if (swapped) std::swap(i, j);
      const Eigen::Vector2d xa = KeypointAt(ka, i), xb = KeypointAt(kb, j);
      const auto world = truth.Lift(pa, xa, 0.005);  // 5 mm: the depth must be exact here
      if (!world) continue;
      const Eigen::Vector3d in_b = pb.gt_cam_from_world * *world;
      if (!(in_b.z() > 0)) continue;
      const Eigen::Vector2d predicted = ImageFromCamera(truth.CameraOf(pb), in_b);
      const Eigen::Vector2d r = xb - predicted;
      if (!(r.norm() <= 3)) continue;  // a wrong match (or no projection), not a bias
      bias.Add(r, predicted - xa);
      if (cells > 0 && (gap == 0 || (gap == 1 && is_left(pb)))) {
        (gap == 0 ? stereo_map : gap_one_map).Add(xa, ka.Scale(i), r, predicted - xa);
      }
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
  if (cells > 0) {
    stereo_map.Print("left-right, frame gap 0");
    gap_one_map.Print("left-left, frame gap 1");
  }
  return 0;
}

// Rewrites PROJECT's keypoints to ideal ones, in place. benthic-sfm's own tracks (BuildTracks
// over the pairs it would use) each get one true 3D point: of its keypoints lifted into the
// world with the true depth (gt/depth is the left images'; a right keypoint is lifted with its
// frame's left map), the one whose projections agree with the most of the track's keypoints.
// Every keypoint of the track within 3 px of that point's true projection is moved onto it,
// plus Gaussian noise of `sigma` px (a hash of the keypoint: the same input gives the same
// output). The rest (wrong matches, tracks with no
// depth, keypoints in no track) stay as they were. The matches are unchanged, so a mapper run on
// the result sees the same correspondences without the features' systematic error: what is left
// of its error is the mapper's own.
int Idealise(const std::string& project_dir, const std::string& survey, double sigma) {
  Project project = Project::Open(project_dir);
  Database& db = project.Db();
  SurveyTruth truth(db, survey);
  // Mono input: the tracks do not depend on the mode, and every project has it.
  const Tracks tracks = BuildTracks(ReadSfmInput(db, false, CorrespondenceOptions{}));
  std::map<ImageId, Keypoints> keypoints;
  for (const auto& [id, track] : tracks.track_of) {
    if (truth.pose_of.count(id)) keypoints.emplace(id, *db.ReadKeypoints(id));
  }
  // A track element's true projection of a world point (NaN behind the camera).
  const auto projection = [&](const TrackElement& e, const Eigen::Vector3d& world) {
    const PosePair& pose = truth.pose_of.at(e.image_id);
    const Eigen::Vector3d in_camera = pose.gt_cam_from_world * world;
    return in_camera.z() > 0
               ? ImageFromCamera(truth.CameraOf(pose), in_camera)
               : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  };
  long moved = 0, kept = 0, no_point = 0;
  double shift = 0;  // sum of the moved keypoints' distances from their ideal positions
  for (const auto& elements : tracks.elements) {
    // The point whose projections come within 3 px of the most keypoints of the track, from
    // every keypoint that lifts (left ones with their depth, right ones with the left depth
    // map; a depth on a surface as steep as 5 cm between neighbouring pixels counts, though
    // across an occluding edge it is a blend and the point floats between the two surfaces,
    // which the count then rejects). Ties go to the first: left images first, in id order.
    std::optional<Eigen::Vector3d> point;
    int best = 0;
    for (const bool left : {true, false}) {
      for (const TrackElement& e : elements) {
        const PosePair& pose = truth.pose_of.at(e.image_id);
        if (SurveyTruth::IsLeft(pose) != left) continue;
        const Eigen::Vector2d x = KeypointAt(keypoints.at(e.image_id), e.point2d_idx);
        const auto world = left ? truth.Lift(pose, x, 0.05) : truth.LiftRight(pose, x, 0.05);
        if (!world) continue;
        int near = 0;
        for (const TrackElement& other : elements) {
          const Eigen::Vector2d y = KeypointAt(keypoints.at(other.image_id), other.point2d_idx);
          near += (projection(other, *world) - y).norm() <= 3;
        }
        if (near > best) {
          best = near;
          point = world;
        }
      }
    }
    if (!point) {
      no_point += static_cast<long>(elements.size());
      continue;
    }
    for (const TrackElement& e : elements) {
      const PosePair& pose = truth.pose_of.at(e.image_id);
      Keypoints& k = keypoints.at(e.image_id);
      const std::size_t i = e.point2d_idx;
      const Eigen::Vector2d x = KeypointAt(k, i);
      const Eigen::Vector2d ideal = projection(e, *point);
      if (!((ideal - x).norm() <= 3)) {
        ++kept;
        continue;
      }
      // The noise is a function of the frame, the side and the keypoint's index, so projects
      // with the same features (a stereo and a mono one) get the same noise.
      const int side = SurveyTruth::IsLeft(pose) ? 0 : 1;
      const auto index = static_cast<std::int64_t>(i);
      const auto gauss = [&](int axis) {
        return HashToGaussian(HashInts(7, pose.frame, side, index, 2 * axis),
                              HashInts(7, pose.frame, side, index, 2 * axis + 1));
      };
      const Eigen::Vector2d noisy = ideal + sigma * Eigen::Vector2d(gauss(0), gauss(1));
      shift += (ideal - x).norm();
      k.data[i * k.cols] = static_cast<float>(noisy.x());
      k.data[i * k.cols + 1] = static_cast<float>(noisy.y());
      ++moved;
    }
  }
  Database::Transaction transaction(db);
  for (const auto& [id, k] : keypoints) db.WriteKeypoints(id, k);
  transaction.Commit();
  std::printf("%s: %zu tracks; %ld keypoints moved onto their track's true point, plus noise of "
              "%.2f px (they were %.3f px from it on average); left as they were: %ld more than "
              "3 px off, %ld in tracks with no true depth\n",
              project_dir.c_str(), tracks.elements.size(), moved, sigma,
              moved ? shift / moved : 0.0, kept, no_point);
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
  if (mode == "bias" && (argc == 4 || argc == 5)) {
    return MatchBias(argv[2], argv[3], argc == 5 ? std::stoi(argv[4]) : 0);
  }
  if (mode == "ideal" && argc == 5) return Idealise(argv[2], argv[3], std::stod(argv[4]));
  if (mode == "middlebury" && argc == 5) return Middlebury(argv[2], argv[3], argv[4]);
  std::fprintf(stderr,
               "usage: bench_stereo synth PROJECT SURVEY\n"
               "       bench_stereo bias PROJECT SURVEY [CELLS]\n"
               "       bench_stereo ideal PROJECT SURVEY SIGMA_PX\n"
               "       bench_stereo middlebury PROJECT GT_DISPARITY SCALE|auto\n");
  return 2;
}
