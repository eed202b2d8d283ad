// The CGAL translation unit of the AABB tree (closest points on triangles) and of the manifold
// check. Kept to this one file: CGAL is slow to compile.
#include "benthic/eval/surface.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <tbb/parallel_for.h>

#include <array>
#include <optional>

#include "benthic/core/error.h"

namespace benthic {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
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

std::vector<SurfaceHit> TriangleSurface::Closest(const std::vector<Eigen::Vector3d>& queries,
                                                 const QueryProgress& progress) const {
  std::vector<SurfaceHit> hits(queries.size());
  std::optional<Progress> report;
  if (progress.sink) report.emplace(*progress.sink, progress.stage, progress.step, queries.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        hits[i] = Closest(queries[i]);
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
