#include "benthic/matching/stereo_matcher.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "benthic/matching/rectified_keypoints.h"
#include "testing/synthetic_rig.h"

namespace benthic {
namespace {

using namespace testing;

// A frame whose true correspondences are known, with decoys: right keypoints carrying the very
// descriptor of a true match but off the epipolar band, or at a depth outside the range.
struct Frame {
  Keypoints left_k, right_k;
  Descriptors left_d, right_d;
  std::map<std::uint32_t, std::uint32_t> truth;  // left index -> right index
};

Frame MakeFrame(const StereoRig& rig, double band_px, bool vertical = false) {
  std::mt19937 rng(7);
  Frame f;
  const StereoGeometry g(rig);
  const auto points = PointsInView(rig, 300, 1.0, 3.0, 5);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto descriptor = RandomDescriptor(rng);
    AppendKeypoint(f.left_k, ImageFromCamera(rig.left, points[i]));
    AppendDescriptor(f.left_d, descriptor);
    f.truth[i] = f.right_k.rows;
    AppendKeypoint(f.right_k, ImageFromCamera(rig.right, rig.right_from_left * points[i]));
    AppendDescriptor(f.right_d, Perturbed(descriptor, rng, 3));
    // Decoy 1: the exact descriptor, 3 band widths off the epipolar line (across the baseline).
    const Eigen::Vector2d true_right = ImageFromCamera(rig.right, rig.right_from_left * points[i]);
    const Eigen::Vector2d across = vertical ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    AppendKeypoint(f.right_k, true_right + (3 * band_px + 1) * across);
    AppendDescriptor(f.right_d, descriptor);
    // Decoy 2: the exact descriptor on the epipolar line at 40 m, beyond the depth range.
    const Eigen::Vector3d far = points[i] * (40.0 / points[i].z());
    AppendKeypoint(f.right_k, ImageFromCamera(rig.right, rig.right_from_left * far));
    AppendDescriptor(f.right_d, descriptor);
  }
  return f;
}

FeatureMatches Match(const Frame& f, const StereoRig& rig, const StereoBand& band) {
  const StereoGeometry g(rig);
  return MatchStereo(RectifyLeftKeypoints(g, f.left_k), f.left_d, RectifyRightKeypoints(g, f.right_k),
                     f.right_d, band);
}

StereoBand BandForDepths(const StereoRig& rig, double z0, double z1) {
  const StereoGeometry g(rig);
  StereoBand band;
  band.min_disparity = g.DisparityFromDepth(z1);
  band.max_disparity = g.DisparityFromDepth(z0);
  band.gradient.enabled = false;  // random depths: no surface (tested below)
  return band;
}

TEST(StereoMatcher, KeepsEveryTrueMatchAndNoDecoy) {
  for (bool vertical : {false, true}) {
    const StereoRig rig = TestRig(vertical);
    const StereoBand band = BandForDepths(rig, 0.8, 5.0);
    const Frame f = MakeFrame(rig, band.band_px, vertical);
    const FeatureMatches matches = Match(f, rig, band);
    EXPECT_EQ(matches.size(), f.truth.size()) << (vertical ? "vertical" : "horizontal");
    for (const auto& [l, r] : matches) EXPECT_EQ(f.truth.at(l), r);
  }
}

TEST(StereoMatcher, WithoutTheDepthRangeTheFarDecoyCompetes) {
  // Any positive disparity: the far decoy (the very descriptor) sits in the band and wins.
  // The depth range is what rejects it.
  const StereoRig rig = TestRig();
  StereoBand band;
  band.min_disparity = 0.01;
  band.gradient.enabled = false;
  const Frame f = MakeFrame(rig, band.band_px);
  std::size_t right = 0;
  for (const auto& [l, r] : Match(f, rig, band)) right += f.truth.at(l) == r;
  EXPECT_LT(right, f.truth.size() / 10);
}

TEST(StereoMatcher, BandEdge) {
  const StereoRig rig = TestRig();
  const StereoGeometry g(rig);
  const StereoBand band = BandForDepths(rig, 0.5, 5.0);
  std::mt19937 rng(3);
  const auto d = RandomDescriptor(rng);
  const Eigen::Vector3d p(0.1, -0.05, 2.0);
  const Eigen::Vector2d l = ImageFromCamera(rig.left, p);
  const Eigen::Vector2d r = ImageFromCamera(rig.right, rig.right_from_left * p);
  for (double offset : {band.band_px - 0.05, band.band_px + 0.05}) {
    // Move the right keypoint across the rectified rows by `offset` (the rectified row of a
    // pixel changes by about one per pixel of image row here).
    Frame f;
    AppendKeypoint(f.left_k, l);
    AppendDescriptor(f.left_d, d);
    Eigen::Vector2d moved = r;
    for (int it = 0; it < 20; ++it) {  // Newton on the row difference
      const double e = g.RectifyRight(moved).row - g.RectifyLeft(l).row - offset;
      const double slope = g.RectifyRight(Eigen::Vector2d(moved + Eigen::Vector2d(0, 1e-3))).row -
                           g.RectifyRight(moved).row;
      moved.y() -= e * 1e-3 / slope;
    }
    AppendKeypoint(f.right_k, moved);
    AppendDescriptor(f.right_d, d);
    EXPECT_EQ(Match(f, rig, band).size(), offset < band.band_px ? 1u : 0u) << offset;
  }
}

TEST(StereoMatcher, RatioTestRejectsTwinsInTheBand) {
  const StereoRig rig = TestRig();
  const StereoGeometry g(rig);
  const StereoBand band = BandForDepths(rig, 0.5, 5.0);
  std::mt19937 rng(4);
  const auto d = RandomDescriptor(rng);
  Frame f;
  const Eigen::Vector3d p(0.1, -0.05, 2.0);
  AppendKeypoint(f.left_k, ImageFromCamera(rig.left, p));
  AppendDescriptor(f.left_d, d);
  for (double z : {2.0, 2.5}) {  // both in the band and in range
    AppendKeypoint(f.right_k, ImageFromCamera(rig.right, rig.right_from_left * (p * (z / 2.0))));
    AppendDescriptor(f.right_d, Perturbed(d, rng, 1));
  }
  EXPECT_TRUE(Match(f, rig, band).empty());
}

TEST(StereoMatcher, DisparityGradientKeepsASurfaceAndDropsMismatches) {
  // Matches of a tilted plane (disparity 100 + 0.05 x) on a 20 px grid, every 17th shifted along
  // the epipolar line by 30 px (a mismatch), and one match far from all others.
  std::vector<RectifiedPoint> left, right;
  FeatureMatches matches;
  std::set<std::uint32_t> wrong;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) {
      const auto i = static_cast<std::uint32_t>(left.size());
      RectifiedPoint l;
      l.column = 20.0f * x;
      l.row = 20.0f * y;
      RectifiedPoint r = l;
      r.column -= 100 + 0.05f * l.column + (i % 17 == 0 ? 30 : 0);
      if (i % 17 == 0) wrong.insert(i);
      left.push_back(l);
      right.push_back(r);
      matches.emplace_back(i, i);
    }
  }
  RectifiedPoint far;
  far.column = 5000;
  far.row = 5000;
  left.push_back(far);
  right.push_back(far);
  matches.emplace_back(static_cast<std::uint32_t>(left.size() - 1), static_cast<std::uint32_t>(left.size() - 1));
  const FeatureMatches kept = FilterByDisparityGradient(matches, left, right, DisparityGradient{});
  EXPECT_EQ(kept.size(), 200 - wrong.size());
  for (const auto& [i, j] : kept) EXPECT_FALSE(wrong.count(i)) << i;
}

// Each test's share is counted, so that a frame whose filters drop nearly everything can say
// which did.
TEST(StereoMatcher, CountsWhatEachTestDrops) {
  const StereoRig rig = TestRig();
  StereoBand band = BandForDepths(rig, 0.8, 5.0);
  Frame f = MakeFrame(rig, band.band_px);
  const auto set_scale = [](Keypoints& k, std::uint32_t i, float scale) {
    k.data[i * 6 + 2] = k.data[i * 6 + 5] = scale;
  };
  for (std::uint32_t i = 0; i < 30; ++i) {  // coarser than --max-scale on both sides
    set_scale(f.left_k, i, 12);
    set_scale(f.right_k, f.truth.at(i), 12);
  }
  for (std::uint32_t i = 30; i < 50; ++i) set_scale(f.right_k, f.truth.at(i), 2);  // ratio 2
  const StereoGeometry g(rig);
  StereoFilterCounts counts;
  const FeatureMatches matches = MatchStereo(RectifyLeftKeypoints(g, f.left_k), f.left_d,
                                             RectifyRightKeypoints(g, f.right_k), f.right_d,
                                             band, &counts);
  EXPECT_EQ(counts.candidates, 300);
  EXPECT_EQ(counts.coarse, 30);
  EXPECT_EQ(counts.shape, 20);
  EXPECT_EQ(counts.gradient, 0);
  EXPECT_EQ(counts.kept, 250);
  EXPECT_EQ(matches.size(), 250u);
  band.max_scale_px = 12;  // inclusive: the coarse ones pass
  MatchStereo(RectifyLeftKeypoints(g, f.left_k), f.left_d, RectifyRightKeypoints(g, f.right_k),
              f.right_d, band, &counts);
  EXPECT_EQ(counts.coarse, 0);
  EXPECT_EQ(counts.kept, 280);
}

TEST(StereoMatcher, EmptyFrames) {
  const StereoRig rig = TestRig();
  Frame f;
  EXPECT_TRUE(Match(f, rig, StereoBand{}).empty());
}

}  // namespace
}  // namespace benthic
