// Nearest neighbours in a point cloud through CGAL's k-d tree (Orthogonal_k_neighbor_search).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <tbb/parallel_for.h>

#include <boost/iterator/counting_iterator.hpp>
#include <optional>

#include "benthic/eval/surface.h"

namespace benthic {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using PointMap = CGAL::Pointer_property_map<Point>::type;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<Kernel>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using KdTree = Search::Tree;

}  // namespace

struct PointCloudIndex::Tree {
  std::vector<Point> points;
  std::optional<KdTree> tree;
};

PointCloudIndex::PointCloudIndex(const std::vector<Eigen::Vector3d>& points)
    : tree_(std::make_unique<Tree>()) {
  tree_->points.reserve(points.size());
  for (const auto& p : points) tree_->points.emplace_back(p.x(), p.y(), p.z());
  const PointMap map = CGAL::make_property_map(tree_->points);
  tree_->tree.emplace(boost::counting_iterator<std::size_t>(0),
                      boost::counting_iterator<std::size_t>(points.size()), KdTree::Splitter(),
                      Traits(map));
  tree_->tree->build();
}

PointCloudIndex::~PointCloudIndex() = default;

std::vector<SurfaceHit> PointCloudIndex::Nearest(const std::vector<Eigen::Vector3d>& queries,
                                                 const QueryProgress& progress) const {
  std::vector<SurfaceHit> hits(queries.size());
  std::optional<Progress> report;
  if (progress.sink) report.emplace(*progress.sink, progress.stage, progress.step, queries.size());
  const PointMap map = CGAL::make_property_map(tree_->points);
  const Search::Distance distance(map);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const Point q(queries[i].x(), queries[i].y(), queries[i].z());
                        Search search(*tree_->tree, q, 1, 0, true, distance);
                        const std::size_t nearest = search.begin()->first;
                        const Point& p = tree_->points[nearest];
                        hits[i].point = {p.x(), p.y(), p.z()};
                        hits[i].vertex = static_cast<int>(nearest);
                        hits[i].distance = (hits[i].point - queries[i]).norm();
                      }
                      if (report) report->Advance(range.size());
                    });
  return hits;
}

}  // namespace benthic
