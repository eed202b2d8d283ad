// The CGAL translation unit of the AABB tree (closest points on triangles) and of the manifold
// check. Kept to this one file: CGAL is slow to compile.
#include "benthic/eval/surface.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// Plain double arithmetic: the closest point is a construction, computed in doubles with any
// kernel; the filtered predicates of Epick only slowed the tree traversal (about 2x).
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Triangles = std::vector<Triangle>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point ToCgal(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

struct TriangleSurface::Tree {
  Triangles triangles;
  std::vector<int> face_of;  // the model's face index of each triangle in the tree
  AabbTree tree;
};

TriangleSurface::TriangleSurface(const Model& mesh) : tree_(std::make_unique<Tree>()) {
  normals_.resize(mesh.faces.size(), Eigen::Vector3d::UnitZ());
  tree_->triangles.reserve(mesh.faces.size());
  tree_->face_of.reserve(mesh.faces.size());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const Eigen::Vector3i& f = mesh.faces[i];
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d n = (mesh.vertices[f[1]] - a).cross(mesh.vertices[f[2]] - a);
    if (!(n.norm() > 0)) continue;  // degenerate: no closest point of its own
    normals_[i] = n.normalized();
    tree_->triangles.emplace_back(ToCgal(a), ToCgal(mesh.vertices[f[1]]),
                                  ToCgal(mesh.vertices[f[2]]));
    tree_->face_of.push_back(static_cast<int>(i));
  }
  if (tree_->triangles.empty()) {
    throw BadInput(mesh.path + ": every triangle has zero area; no surface to measure against");
  }
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
  tree_->tree.accelerate_distance_queries();
}

TriangleSurface::~TriangleSurface() = default;

SurfaceHit TriangleSurface::Closest(const Eigen::Vector3d& query) const {
  const auto [point, id] = tree_->tree.closest_point_and_primitive(ToCgal(query));
  SurfaceHit hit;
  hit.point = {point.x(), point.y(), point.z()};
  hit.face = tree_->face_of[id - tree_->triangles.cbegin()];
  hit.distance = (hit.point - query).norm();
  return hit;
}

namespace {

// Spreads the low 21 bits of v so that two zero bits follow each (for a 63-bit Morton code).
std::uint64_t Spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffff;
  v = (v | v << 16) & 0x1f0000ff0000ff;
  v = (v | v << 8) & 0x100f00f00f00f00f;
  v = (v | v << 4) & 0x10c30c30c30c30c3;
  v = (v | v << 2) & 0x1249249249249249;
  return v;
}

// The queries in Morton (Z-curve) order: neighbours in the order are neighbours in space.
std::vector<std::size_t> SpatialOrder(const std::vector<Eigen::Vector3d>& queries) {
  Eigen::Vector3d lo = queries.front(), hi = queries.front();
  for (const auto& q : queries) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double cell = std::max((hi - lo).maxCoeff(), 1e-12) / 2097151;
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(queries.size());
  tbb::parallel_for(std::size_t(0), queries.size(), [&](std::size_t i) {
    const Eigen::Vector3d c = (queries[i] - lo) / cell;
    keyed[i] = {Spread(static_cast<std::uint64_t>(c.x())) |
                    Spread(static_cast<std::uint64_t>(c.y())) << 1 |
                    Spread(static_cast<std::uint64_t>(c.z())) << 2,
                i};
  });
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(queries.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace

// Queries run in Morton order in chunks; within a chunk each query starts from the previous
// query's answer (a nearby point on the surface), which bounds the tree search tightly from the
// start. The first query of a chunk uses CGAL's own hint (its k-d tree of reference points).
std::vector<SurfaceHit> TriangleSurface::Closest(const std::vector<Eigen::Vector3d>& queries,
                                                 const QueryProgress& progress) const {
  std::vector<SurfaceHit> hits(queries.size());
  if (queries.empty()) return hits;
  std::optional<Progress> report;
  if (progress.sink) report.emplace(*progress.sink, progress.stage, progress.step, queries.size());
  const std::vector<std::size_t> order = SpatialOrder(queries);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      AabbTree::Point_and_primitive_id previous;
                      for (std::size_t k = range.begin(); k != range.end(); ++k) {
                        const std::size_t i = order[k];
                        const Point q = ToCgal(queries[i]);
                        previous = k == range.begin()
                                       ? tree_->tree.closest_point_and_primitive(q)
                                       : tree_->tree.closest_point_and_primitive(q, previous);
                        SurfaceHit& hit = hits[i];
                        hit.point = {previous.first.x(), previous.first.y(), previous.first.z()};
                        hit.face = tree_->face_of[previous.second - tree_->triangles.cbegin()];
                        hit.distance = (hit.point - queries[i]).norm();
                      }
                      if (report) report->Advance(range.size());
                    });
  return hits;
}

void CheckManifoldMesh(const Model& model) {
  if (!model.IsMesh()) {
    throw BadInput(model.path + ": has no faces; the ground truth must be a mesh");
  }
  std::vector<std::array<std::size_t, 3>> polygons(model.faces.size());
  for (std::size_t i = 0; i < model.faces.size(); ++i) {
    for (int k = 0; k < 3; ++k) polygons[i][k] = static_cast<std::size_t>(model.faces[i][k]);
  }
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw BadInput(model.path + ": is not a manifold, consistently oriented mesh (an edge shared "
                   "by more than two triangles, a vertex joining separate fans, a repeated or "
                   "flipped triangle); repair it first, e.g. with CGAL's polygon soup repair");
  }
}

}  // namespace benthic
