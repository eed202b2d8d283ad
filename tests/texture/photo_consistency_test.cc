// The photo-consistency test: an occluder's colour among a face's views is found, the views of a
// surface under changing light and range are kept.
#include "benthic/texture/photo_consistency.h"

#include <gtest/gtest.h>

namespace benthic {
namespace {

TEST(PhotoConsistency, AnOccludersViewIsTheOutlier) {
  // Five views of a grey-green rock (brightness and the water's tint vary with the view) and
  // one that saw an orange fish in front of it.
  const std::vector<Eigen::Vector3f> colours = {{0.10f, 0.20f, 0.18f}, {0.08f, 0.19f, 0.18f},
                                                {0.12f, 0.24f, 0.20f}, {0.60f, 0.25f, 0.05f},
                                                {0.09f, 0.17f, 0.16f}, {0.11f, 0.22f, 0.21f}};
  EXPECT_EQ(InconsistentViews(colours), std::vector<int>{3});
}

TEST(PhotoConsistency, ViewsOfOneSurfaceAreKept) {
  // Twice as bright in one view (closer to the lights), a little redder in another (nearer).
  const std::vector<Eigen::Vector3f> colours = {{0.10f, 0.20f, 0.18f}, {0.20f, 0.40f, 0.36f},
                                                {0.13f, 0.21f, 0.18f}, {0.09f, 0.18f, 0.17f}};
  EXPECT_TRUE(InconsistentViews(colours).empty());
}

TEST(PhotoConsistency, AtMostHalfTheViewsGo) {
  // Three views of the surface and two of a fish: the fish's two go; with two views there is
  // no majority to judge by, and none goes.
  const std::vector<Eigen::Vector3f> colours = {{0.10f, 0.20f, 0.18f}, {0.10f, 0.21f, 0.19f},
                                                {0.10f, 0.20f, 0.18f}, {0.70f, 0.20f, 0.02f},
                                                {0.72f, 0.21f, 0.02f}};
  EXPECT_EQ(InconsistentViews(colours), (std::vector<int>{3, 4}));
  EXPECT_TRUE(InconsistentViews({{0.1f, 0.2f, 0.2f}, {0.7f, 0.2f, 0.02f}}).empty());  // too few
}

TEST(PhotoConsistency, RejectRemovesTheOutliersFromEachFace) {
  FaceObservations obs;
  obs.faces.resize(2);
  for (int v = 0; v < 4; ++v) {
    FaceObservation o;
    o.view = v;
    o.colour = v == 2 ? Eigen::Vector3f(0.9f, 0.1f, 0.1f) : Eigen::Vector3f(0.2f, 0.3f, 0.3f);
    obs.faces[0].push_back(o);
    obs.faces[1].push_back(o);
  }
  obs.faces[1].resize(2);  // too few views to test
  EXPECT_EQ(RejectInconsistentViews(obs), 1u);
  ASSERT_EQ(obs.faces[0].size(), 3u);
  for (const FaceObservation& o : obs.faces[0]) EXPECT_NE(o.view, 2);
  EXPECT_EQ(obs.faces[1].size(), 2u);
}

}  // namespace
}  // namespace benthic
