#pragma once
// Exact closest points on a triangle surface through a CGAL AABB tree (built once, with CGAL's
// accelerated distance queries), and nearest neighbours in a point cloud through a CGAL k-d
// tree. Queries of many points run in parallel (oneTBB) and report progress.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/eval/model.h"

namespace benthic {

struct SurfaceHit {
  Eigen::Vector3d point;   // the closest point
  int face = -1;           // the face of the model it lies on (-1 for a cloud)
  int vertex = -1;         // the nearest vertex for a cloud (-1 for a mesh)
  double distance = 0;     // |query - point|
};

// What a progress step reports when queries are given one.
struct QueryProgress {
  ProgressSink* sink = nullptr;
  std::string stage = "eval";
  std::string step;
};

class TriangleSurface {
 public:
  // Degenerate (zero-area) triangles are left out; a mesh with none left is refused (BadInput).
  explicit TriangleSurface(const Model& mesh);
  ~TriangleSurface();
  TriangleSurface(const TriangleSurface&) = delete;
  TriangleSurface& operator=(const TriangleSurface&) = delete;

  SurfaceHit Closest(const Eigen::Vector3d& query) const;
  std::vector<SurfaceHit> Closest(const std::vector<Eigen::Vector3d>& queries,
                                  const QueryProgress& progress = {}) const;
  // The unit normal of face `face` (right-hand rule on its vertex order).
  const Eigen::Vector3d& FaceNormal(int face) const { return normals_[face]; }

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::vector<Eigen::Vector3d> normals_;
};

class PointCloudIndex {
 public:
  explicit PointCloudIndex(const std::vector<Eigen::Vector3d>& points);
  ~PointCloudIndex();
  PointCloudIndex(const PointCloudIndex&) = delete;
  PointCloudIndex& operator=(const PointCloudIndex&) = delete;

  std::vector<SurfaceHit> Nearest(const std::vector<Eigen::Vector3d>& queries,
                                  const QueryProgress& progress = {}) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace benthic
