#pragma once
// The zero set of a function sampled at the corners of a linear octree's leaves, extracted
// without cracks between leaves of different sizes, on any octree (no balance is needed).
//
// The idea is Kazhdan et al.'s ("Unconstrained isosurface extraction on arbitrary octrees", SGP
// 2007): iso-vertices lie on the minimal edges (the edges between consecutive corners along a
// line, whatever the sizes of the leaves around it) and each leaf's polygons are closed from
// iso-segments computed on the minimal faces (a face of the smaller of the two leaves it
// separates), so the two leaves beside a face use the same segments. Ours:
//  - a minimal face's boundary is its four edges subdivided at every leaf corner on them; its
//    sign changes alternate in and out of the positive region going round, and each crossing
//    into the positive region is joined to the next crossing out of it (positive regions are
//    cut off, the same choice from both sides);
//  - a leaf chains the segments of all the minimal faces that tile its six faces into loops,
//    each oriented so that the polygon's normal points to positive values; a loop of two (two
//    crossings on one line) has no area and is dropped;
//  - a loop is triangulated by the triangulation of least area among those whose diagonals join
//    vertices on no common face of the leaf (such a diagonal cannot be another polygon's edge or
//    diagonal); when there is none, a fan around a vertex added at the loop's centroid.
// Every segment belongs to the two leaves beside its face, in opposite directions, so the mesh
// has no boundary except at the cube's faces: each directed edge is matched by its reverse. And
// an edge is shared by exactly two triangles: a diagonal by the two halves of its loop; a segment
// joining crossings on two lines by the two leaves beside its face; one joining two crossings
// on one line (a minimal face with a corner between them) can come from two of the four faces
// around that line only, and two adjacent ones, since the leaves that put a corner between the
// crossings cut the two faces beside them there; both used, the leaf between them has the
// dropped loop of two.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "benthic/core/progress.h"
#include "benthic/mesh/linear_octree.h"

namespace benthic {

struct IsoSurface {
  // A vertex on the minimal edge between corners a < b (indices into the octree's corners), at
  // (1 - t) a + t b, where the linear interpolation of the values is zero.
  struct EdgeVertex {
    std::uint32_t a = 0, b = 0;
    float t = 0;
  };
  std::vector<EdgeVertex> edge_vertices;
  // Vertices added at the centroid of a loop: centroid k is the mean of the edge vertices
  // centroid_members[centroid_offsets[k] .. centroid_offsets[k + 1]).
  std::vector<std::uint32_t> centroid_offsets{0};
  std::vector<std::uint32_t> centroid_members;
  // Triangles: indices into the edge vertices, then the centroids (edge_vertices.size() + k).
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::Vector3d> positions;  // every vertex, metres

  std::size_t CentroidCount() const { return centroid_offsets.size() - 1; }
  std::size_t VertexCount() const { return edge_vertices.size() + CentroidCount(); }
};

// `values` holds one value per octree corner (octree.corners' order); a value below zero is
// inside, zero or above outside. Faces are oriented with their normal towards the outside.
// Deterministic: the same for any number of threads. Runs on oneTBB.
IsoSurface ExtractIsoSurface(const LinearOctree& octree, std::span<const float> values,
                             ProgressSink& progress = NoProgress());

}  // namespace benthic
