#pragma once
// Nearest samples of a point cloud: a k-d tree (Open3D's KDTreeFlann, kept out of this header)
// built once over the positions. Queries are const and may run from many threads at once.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace benthic {

struct Neighbour {
  std::size_t index = 0;  // into the positions the index was built on
  double distance = 0;    // metres
};

class SampleIndex {
 public:
  explicit SampleIndex(const std::vector<Eigen::Vector3d>& positions);
  ~SampleIndex();
  SampleIndex(const SampleIndex&) = delete;
  SampleIndex& operator=(const SampleIndex&) = delete;

  std::size_t size() const { return size_; }
  // The k nearest positions to `query`, nearest first (fewer when the cloud is smaller).
  std::vector<Neighbour> Nearest(const Eigen::Vector3d& query, int k) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::size_t size_ = 0;
};

}  // namespace benthic
