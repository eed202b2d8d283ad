#include "benthic/mesh/fssr.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/mesh/linear_octree.h"
#include "benthic/mesh/octree_isosurface.h"
#include "corner_signs.h"
#include "fssr_evaluate.h"
#include "fssr_samples.h"

namespace benthic {
namespace {

// Gives the vertices without a normal (zero) the area-weighted normal of their faces (+z for a
// vertex without faces).
void FillMissingNormals(TriangleMesh& mesh) {
  if (std::none_of(mesh.normals.begin(), mesh.normals.end(), [](const Eigen::Vector3f& n) { return n.isZero(); })) return;
  std::vector<Eigen::Vector3d> sums(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d n = (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                                  .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    for (int k = 0; k < 3; ++k) sums[f[k]] += n;
  }
  for (std::size_t i = 0; i < sums.size(); ++i) {
    if (!mesh.normals[i].isZero()) continue;
    const double norm = sums[i].norm();
    mesh.normals[i] = norm > 0 ? Eigen::Vector3f((sums[i] / norm).cast<float>()) : Eigen::Vector3f::UnitZ();
  }
}

// The mesh of the isosurface with each vertex's confidence, normal and colour: an edge vertex
// takes them from `data` (F's gradient as its normal; zero where there is none); a centroid the
// smallest confidence and the mean normal and colour of its loop.
TriangleMesh MeshOfSurface(IsoSurface&& surface, const FssrVertexData& data) {
  TriangleMesh mesh;
  mesh.vertices = std::move(surface.positions);
  mesh.faces = std::move(surface.faces);
  const std::size_t edges = surface.edge_vertices.size();
  const bool coloured = !data.colours.empty();
  mesh.confidences.resize(surface.VertexCount());
  mesh.normals.resize(surface.VertexCount());
  if (coloured) mesh.colours.resize(surface.VertexCount());
  tbb::parallel_for(std::size_t{0}, edges, [&](std::size_t i) {
    mesh.confidences[i] = data.weights[i];
    const float norm = data.gradients[i].norm();
    mesh.normals[i] = norm > 0 ? Eigen::Vector3f(data.gradients[i] / norm) : Eigen::Vector3f::Zero();
    if (coloured) mesh.colours[i] = data.colours[i];
  });
  for (std::size_t k = 0; k < surface.CentroidCount(); ++k) {
    float confidence = std::numeric_limits<float>::infinity();
    Eigen::Vector3f colour = Eigen::Vector3f::Zero(), normal = Eigen::Vector3f::Zero();
    const std::uint32_t begin = surface.centroid_offsets[k], end = surface.centroid_offsets[k + 1];
    for (std::uint32_t m = begin; m < end; ++m) {
      const std::uint32_t member = surface.centroid_members[m];
      confidence = std::min(confidence, mesh.confidences[member]);
      normal += mesh.normals[member];
      if (coloured) colour += mesh.colours[member];
    }
    mesh.confidences[edges + k] = confidence;
    mesh.normals[edges + k] = normal.norm() > 0 ? normal.normalized() : Eigen::Vector3f::Zero();
    if (coloured) mesh.colours[edges + k] = colour / static_cast<float>(end - begin);
  }
  return mesh;
}

// Removes the faces with a vertex below `min_confidence`, then the vertices no face uses.
void RemoveUnconfidentFaces(TriangleMesh& mesh, double min_confidence) {
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(mesh.faces.size());
  for (const Eigen::Vector3i& f : mesh.faces) {
    if (mesh.confidences[f[0]] >= min_confidence && mesh.confidences[f[1]] >= min_confidence &&
        mesh.confidences[f[2]] >= min_confidence) {
      faces.push_back(f);
    }
  }
  std::vector<int> remap(mesh.vertices.size(), -1);
  for (const Eigen::Vector3i& f : faces) {
    for (int k = 0; k < 3; ++k) remap[f[k]] = 0;
  }
  int next = 0;
  for (std::size_t i = 0; i < remap.size(); ++i) {
    if (remap[i] < 0) continue;
    remap[i] = next;
    mesh.vertices[next] = mesh.vertices[i];
    mesh.confidences[next] = mesh.confidences[i];
    mesh.normals[next] = mesh.normals[i];
    if (mesh.HasColour()) mesh.colours[next] = mesh.colours[i];
    ++next;
  }
  mesh.vertices.resize(next);
  mesh.confidences.resize(next);
  mesh.normals.resize(next);
  if (!mesh.colours.empty()) mesh.colours.resize(next);
  for (Eigen::Vector3i& f : faces) f = Eigen::Vector3i(remap[f[0]], remap[f[1]], remap[f[2]]);
  mesh.faces = std::move(faces);
}

// Seconds since `start`, and restarts it.
double Lap(std::chrono::steady_clock::time_point& start) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - start).count();
  start = now;
  return s;
}

// The steps up to the mesh; what they hold is freed when they return.
TriangleMesh SurfaceMesh(const PointCloud& cloud, const FssrOptions& options,
                         ProgressSink& progress, FssrStats& stats,
                         std::chrono::steady_clock::time_point& start) {
  const FssrSamples samples = PrepareFssrSamples(cloud, options);
  stats.samples = samples.Count();
  stats.skipped = samples.skipped;
  stats.clamped = samples.clamped;
  if (samples.skipped > 0) {
    spdlog::warn("FSSR: {} of {} points have no usable normal, scale or confidence and are left out",
                 samples.skipped, cloud.size());
  }
  const LinearOctree octree = BuildLinearOctree(samples.origin, samples.size, samples.nodes);
  stats.finest_level = octree.depth;
  stats.finest_node = octree.NodeSize(octree.depth);
  stats.octree_nodes = octree.NodeCount();
  stats.leaves = octree.leaves.size();
  stats.leaf_corners = octree.corners.size();
  stats.octree_s = Lap(start);
  spdlog::info("FSSR: {} samples, octree of {} nodes down to level {} ({:.4g} m), {} corners",
               stats.samples, stats.octree_nodes, octree.depth, stats.finest_node, stats.leaf_corners);
  FssrField field = EvaluateFssr(octree, samples, progress);
  stats.unreached_corners = SpreadSigns(octree, field.weights, field.values);
  stats.corners_s = Lap(start);
  IsoSurface surface = ExtractIsoSurface(octree, field.values, progress);
  stats.surface_s = Lap(start);
  const FssrVertexData data =
      RefineFssrVertices(octree, samples, field, options.refine_steps, surface, progress);
  stats.vertices_s = Lap(start);
  return MeshOfSurface(std::move(surface), data);
}

TriangleMesh Reconstruct(const PointCloud& cloud, const FssrOptions& options,
                         ProgressSink& progress, FssrStats& stats) {
  auto start = std::chrono::steady_clock::now();
  TriangleMesh mesh = SurfaceMesh(cloud, options, progress, stats, start);
  stats.faces_before_confidence = mesh.faces.size();
  RemoveUnconfidentFaces(mesh, options.min_confidence);
  FillMissingNormals(mesh);
  stats.vertices = mesh.vertices.size();
  stats.faces = mesh.faces.size();
  stats.mesh_s = Lap(start);
  spdlog::info("FSSR: {} faces, {} kept at confidence {} or more", stats.faces_before_confidence,
               stats.faces, options.min_confidence);
  return mesh;
}

}  // namespace

void FssrOptions::Check() const {
  if (!(std::isfinite(scale_factor) && scale_factor > 0)) {
    throw BadInput("FSSR: scale_factor must be a positive number (got " + std::to_string(scale_factor) + ")");
  }
  if (!(std::isfinite(min_confidence) && min_confidence >= 0)) {
    throw BadInput("FSSR: min_confidence must be zero or more (got " + std::to_string(min_confidence) + ")");
  }
  if (refine_steps < 0 || refine_steps > 10) {
    throw BadInput("FSSR: refine_steps must be between 0 and 10 (got " + std::to_string(refine_steps) + ")");
  }
  if (threads < 0) throw BadInput("FSSR: threads must be zero (all cores) or more (got " + std::to_string(threads) + ")");
}

TriangleMesh ReconstructFssr(const PointCloud& cloud, const FssrOptions& options,
                             ProgressSink& progress, FssrStats* stats) {
  options.Check();
  FssrStats local;
  FssrStats& out = stats ? *stats : local;
  out = FssrStats{};
  if (options.threads == 0) return Reconstruct(cloud, options, progress, out);
  tbb::task_arena arena(options.threads);
  return arena.execute([&] { return Reconstruct(cloud, options, progress, out); });
}

}  // namespace benthic
