// Tracks from matches by union-find, with contradictory tracks cleaned.
#include <gtest/gtest.h>

#include "benthic/sfm/tracks.h"

namespace benthic {
namespace {

SfmInput ThreeImages() {
  SfmInput in;
  for (int i = 1; i <= 3; ++i) {
    SfmImage image{ImageId(i), CameraId(1), FrameId(i), std::to_string(i), {}, {}};
    image.keypoints.assign(5, Eigen::Vector2d::Zero());
    in.images[ImageId(i)] = image;
  }
  return in;
}

TEST(Tracks, ChainsOfMatchesJoinIntoOneTrack) {
  SfmInput in = ThreeImages();
  in.pairs.push_back({ImageId(1), ImageId(2), {{0, 1}, {2, 2}}, std::nullopt});
  in.pairs.push_back({ImageId(2), ImageId(3), {{1, 4}}, std::nullopt});
  const Tracks tracks = BuildTracks(in);
  ASSERT_EQ(tracks.elements.size(), 2u);
  const std::vector<TrackElement> chain{{ImageId(1), 0}, {ImageId(2), 1}, {ImageId(3), 4}};
  const int t = tracks.track_of.at(ImageId(1))[0];
  EXPECT_EQ(tracks.elements[t], chain);
  EXPECT_EQ(tracks.track_of.at(ImageId(3))[4], t);
  EXPECT_EQ(tracks.track_of.at(ImageId(3))[0], -1);
  EXPECT_EQ(tracks.elements[tracks.track_of.at(ImageId(1))[2]].size(), 2u);
  EXPECT_EQ(tracks.conflicting, 0);
}

TEST(Tracks, TwoKeypointsOfOneImageInATrackAreTakenOut) {
  SfmInput in = ThreeImages();
  // 1:0 - 2:0 - 3:0 - 1:3: image 1 twice.
  in.pairs.push_back({ImageId(1), ImageId(2), {{0, 0}}, std::nullopt});
  in.pairs.push_back({ImageId(2), ImageId(3), {{0, 0}}, std::nullopt});
  in.pairs.push_back({ImageId(1), ImageId(3), {{3, 0}}, std::nullopt});
  const Tracks tracks = BuildTracks(in);
  ASSERT_EQ(tracks.elements.size(), 1u);
  const std::vector<TrackElement> kept{{ImageId(2), 0}, {ImageId(3), 0}};
  EXPECT_EQ(tracks.elements[0], kept);
  EXPECT_EQ(tracks.conflicting, 2);
  EXPECT_EQ(tracks.track_of.at(ImageId(1))[0], -1);
  EXPECT_EQ(tracks.track_of.at(ImageId(1))[3], -1);
}

}  // namespace
}  // namespace benthic
