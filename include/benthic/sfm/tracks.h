#pragma once
// Tracks: the sets of keypoints that see one scene point, built from the verified matches of
// every pair (stereo and across frames) by union-find. A track that holds two keypoints of one
// image contradicts itself; those images' keypoints are taken out of it.
#include <map>
#include <vector>

#include "benthic/sfm/correspondences.h"
#include "benthic/model/reconstruction.h"

namespace benthic {

struct Tracks {
  // Each track's elements, ordered by image id then keypoint; every track has at least two
  // elements, in distinct images.
  std::vector<std::vector<TrackElement>> elements;
  // Per image, per keypoint: its track, or -1.
  std::map<ImageId, std::vector<int>> track_of;
  int conflicting = 0;  // elements removed because their track had another keypoint in the image
};

Tracks BuildTracks(const SfmInput& input);

}  // namespace benthic
