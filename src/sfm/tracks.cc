#include "benthic/sfm/tracks.h"

#include <algorithm>
#include <numeric>

namespace benthic {
namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t Find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];  // path halving
    return x;
  }
  void Union(std::size_t a, std::size_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the smaller root wins: deterministic
  }

 private:
  std::vector<std::size_t> parent_;
};

// Removes the elements of images that occur more than once in `track` (sorted).
int RemoveConflicts(std::vector<TrackElement>& track) {
  std::vector<TrackElement> kept;
  int removed = 0;
  for (std::size_t i = 0; i < track.size();) {
    std::size_t j = i;
    while (j < track.size() && track[j].image_id == track[i].image_id) ++j;
    if (j - i == 1) {
      kept.push_back(track[i]);
    } else {
      removed += static_cast<int>(j - i);
    }
    i = j;
  }
  track = std::move(kept);
  return removed;
}

}  // namespace

Tracks BuildTracks(const SfmInput& input) {
  // One node per keypoint: the image's offset plus the keypoint index.
  std::map<ImageId, std::size_t> offset;
  std::vector<TrackElement> node_element;
  for (const auto& [id, image] : input.images) {
    offset[id] = node_element.size();
    for (std::size_t k = 0; k < image.keypoints.size(); ++k) {
      node_element.push_back({id, static_cast<std::uint32_t>(k)});
    }
  }
  UnionFind sets(node_element.size());
  std::vector<bool> matched(node_element.size(), false);
  for (const SfmPair& pair : input.pairs) {
    const std::size_t oa = offset.at(pair.a), ob = offset.at(pair.b);
    for (const auto& [i, j] : pair.matches) {
      sets.Union(oa + i, ob + j);
      matched[oa + i] = matched[ob + j] = true;
    }
  }
  std::map<std::size_t, std::vector<TrackElement>> by_root;
  for (std::size_t n = 0; n < node_element.size(); ++n) {
    if (matched[n]) by_root[sets.Find(n)].push_back(node_element[n]);
  }
  Tracks tracks;
  for (const auto& [id, image] : input.images) tracks.track_of[id].assign(image.keypoints.size(), -1);
  for (auto& [root, track] : by_root) {
    tracks.conflicting += RemoveConflicts(track);  // nodes are in image order already
    if (track.size() < 2) continue;
    const int index = static_cast<int>(tracks.elements.size());
    for (const TrackElement& e : track) tracks.track_of[e.image_id][e.point2d_idx] = index;
    tracks.elements.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace benthic
