// Nearest samples through Open3D's KDTreeFlann (sample_index.h).
#include "benthic/mesh/sample_index.h"

#include <open3d/geometry/KDTreeFlann.h>

#include <cmath>

namespace benthic {

struct SampleIndex::Tree {
  // Open3D 0.16's tree searches the matrix it was given, not its own copy: it lives here.
  Eigen::MatrixXd points;
  open3d::geometry::KDTreeFlann tree;
};

SampleIndex::SampleIndex(const std::vector<Eigen::Vector3d>& positions)
    : tree_(std::make_unique<Tree>()), size_(positions.size()) {
  if (positions.empty()) return;
  tree_->points = Eigen::Map<const Eigen::MatrixXd>(positions.front().data(), 3,
                                                    static_cast<Eigen::Index>(positions.size()));
  tree_->tree.SetMatrixData(tree_->points);
}

SampleIndex::~SampleIndex() = default;

std::vector<Neighbour> SampleIndex::Nearest(const Eigen::Vector3d& query, int k) const {
  std::vector<Neighbour> out;
  if (size_ == 0 || k <= 0) return out;
  std::vector<int> indices;
  std::vector<double> squared;
  const int found = tree_->tree.SearchKNN(query, k, indices, squared);
  out.reserve(found);
  for (int i = 0; i < found; ++i) {
    out.push_back({static_cast<std::size_t>(indices[i]), std::sqrt(squared[i])});
  }
  return out;
}

}  // namespace benthic
