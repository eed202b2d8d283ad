#include "benthic/mesh/octree_isosurface.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>

#include "benthic/core/error.h"
#include "leaf_loops.h"
#include "polygon_triangulation.h"

namespace benthic {
namespace {

// A triangle corner before vertices are numbered: an EdgeId, or kCentroid | k for the k-th
// centroid added in the same chunk of leaves.
constexpr std::uint64_t kCentroid = 0xffffffffULL << 32;

struct ChunkMesh {
  std::vector<std::array<std::uint64_t, 3>> triangles;
  std::vector<EdgeId> centroid_members;
  std::vector<std::uint32_t> centroid_sizes;
};

double EdgeT(std::span<const float> values, EdgeId e) {
  const double va = values[EdgeCornerA(e)], vb = values[EdgeCornerB(e)];
  return va / (va - vb);
}

Eigen::Vector3d CornerPosition(const LinearOctree& octree, std::uint32_t corner) {
  return octree.Position(UnMorton3(octree.corners[corner]));
}

Eigen::Vector3d EdgePosition(const LinearOctree& octree, std::span<const float> values, EdgeId e) {
  const double t = static_cast<float>(EdgeT(values, e));
  return (1 - t) * CornerPosition(octree, EdgeCornerA(e)) + t * CornerPosition(octree, EdgeCornerB(e));
}

// The leaf's faces the minimal edge lies on: bit 2d for the low face across axis d, 2d + 1 for
// the high one.
std::uint32_t FaceMask(const LinearOctree& octree, const Eigen::Vector3i& lo, int side, EdgeId e) {
  const Eigen::Vector3i p = UnMorton3(octree.corners[EdgeCornerA(e)]);
  const Eigen::Vector3i q = UnMorton3(octree.corners[EdgeCornerB(e)]);
  std::uint32_t mask = 0;
  for (int d = 0; d < 3; ++d) {
    if (p[d] == lo[d] && q[d] == lo[d]) mask |= 1u << (2 * d);
    if (p[d] == lo[d] + side && q[d] == lo[d] + side) mask |= 2u << (2 * d);
  }
  return mask;
}

void TriangulateLoop(const LinearOctree& octree, std::span<const float> values, NodeKey leaf,
                     std::span<const EdgeId> loop, ChunkMesh& mesh) {
  const int n = static_cast<int>(loop.size());
  if (n < 3) return;  // two crossings on one line: no area
  if (n == 3) {
    mesh.triangles.push_back({loop[0], loop[1], loop[2]});
    return;
  }
  thread_local std::vector<Eigen::Vector3d> points;
  thread_local std::vector<std::uint32_t> masks;
  thread_local std::vector<std::array<int, 3>> triangles;
  const int side = octree.GridSize(NodeLevel(leaf));
  const Eigen::Vector3i lo = NodeCell(leaf) * side;
  points.clear();
  masks.clear();
  triangles.clear();
  for (EdgeId e : loop) {
    points.push_back(EdgePosition(octree, values, e));
    masks.push_back(FaceMask(octree, lo, side, e));
  }
  if (TriangulateLeastArea(points, masks, triangles)) {
    for (const auto& t : triangles) mesh.triangles.push_back({loop[t[0]], loop[t[1]], loop[t[2]]});
    return;
  }
  const std::uint64_t centroid = kCentroid | mesh.centroid_sizes.size();
  mesh.centroid_sizes.push_back(static_cast<std::uint32_t>(n));
  mesh.centroid_members.insert(mesh.centroid_members.end(), loop.begin(), loop.end());
  for (int i = 0; i < n; ++i) mesh.triangles.push_back({loop[i], loop[(i + 1) % n], centroid});
}

// The distinct edges the chunks' triangles and centroids use, sorted.
std::vector<EdgeId> UsedEdges(std::vector<ChunkMesh>& chunks) {
  std::vector<std::vector<EdgeId>> parts(chunks.size());
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) {
    std::vector<EdgeId>& part = parts[c];
    for (const auto& t : chunks[c].triangles) {
      for (std::uint64_t ref : t) {
        if ((ref & kCentroid) != kCentroid) part.push_back(ref);
      }
    }
    std::sort(part.begin(), part.end());
    part.erase(std::unique(part.begin(), part.end()), part.end());
  });
  std::vector<EdgeId> edges;
  for (auto& part : parts) {
    edges.insert(edges.end(), part.begin(), part.end());
    std::vector<EdgeId>().swap(part);
  }
  tbb::parallel_sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Numbers the vertices (edges in order, then the chunks' centroids in chunk order) and fills
// the surface.
void NumberVertices(const LinearOctree& octree, std::span<const float> values,
                    std::vector<ChunkMesh>& chunks, IsoSurface& surface) {
  const std::vector<EdgeId> edges = UsedEdges(chunks);
  const std::size_t edge_count = edges.size();
  surface.edge_vertices.resize(edge_count);
  surface.positions.resize(edge_count);
  tbb::parallel_for(std::size_t{0}, edge_count, [&](std::size_t i) {
    const float t = static_cast<float>(EdgeT(values, edges[i]));
    surface.edge_vertices[i] = {EdgeCornerA(edges[i]), EdgeCornerB(edges[i]), t};
    surface.positions[i] = EdgePosition(octree, values, edges[i]);
  });
  auto edge_index = [&](EdgeId e) {
    return static_cast<int>(std::lower_bound(edges.begin(), edges.end(), e) - edges.begin());
  };
  std::vector<std::size_t> centroid_base(chunks.size() + 1, 0), face_base(chunks.size() + 1, 0);
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    centroid_base[c + 1] = centroid_base[c] + chunks[c].centroid_sizes.size();
    face_base[c + 1] = face_base[c] + chunks[c].triangles.size();
  }
  surface.faces.resize(face_base.back());
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) {
    for (std::size_t f = 0; f < chunks[c].triangles.size(); ++f) {
      Eigen::Vector3i face;
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t ref = chunks[c].triangles[f][k];
        face[k] = (ref & kCentroid) == kCentroid
                      ? static_cast<int>(edge_count + centroid_base[c] + (ref & 0xffffffffULL))
                      : edge_index(ref);
      }
      surface.faces[face_base[c] + f] = face;
    }
  });
  for (const ChunkMesh& chunk : chunks) {
    std::size_t member = 0;
    for (std::uint32_t size : chunk.centroid_sizes) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t k = 0; k < size; ++k, ++member) {
        const int index = edge_index(chunk.centroid_members[member]);
        surface.centroid_members.push_back(static_cast<std::uint32_t>(index));
        sum += surface.positions[index];
      }
      surface.centroid_offsets.push_back(static_cast<std::uint32_t>(surface.centroid_members.size()));
      surface.positions.push_back(sum / size);
    }
  }
}

}  // namespace

IsoSurface ExtractIsoSurface(const LinearOctree& octree, std::span<const float> values,
                             ProgressSink& progress) {
  Ensure(values.size() == octree.corners.size(),
         "ExtractIsoSurface: one value per octree corner is needed");
  constexpr std::size_t kChunk = 2048;
  const std::size_t chunk_count = (octree.leaves.size() + kChunk - 1) / kChunk;
  std::vector<ChunkMesh> chunks(chunk_count);
  Progress step(progress, "mesh", "fssr: surface on the octree", chunk_count);
  tbb::parallel_for(std::size_t{0}, chunk_count, [&](std::size_t c) {
    thread_local LeafLoops loops;
    OctreeLookup lookup(octree);
    const std::size_t end = std::min(octree.leaves.size(), (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      const NodeKey leaf = octree.leaves[i];
      if (!LeafMayCross(lookup, values, leaf)) continue;
      FindLeafLoops(lookup, values, leaf, loops);
      for (std::size_t k = 0; k < loops.Count(); ++k) {
        const std::span<const EdgeId> loop(loops.vertices.data() + loops.offsets[k],
                                           loops.offsets[k + 1] - loops.offsets[k]);
        TriangulateLoop(octree, values, leaf, loop, chunks[c]);
      }
    }
    step.Advance();
  });
  IsoSurface surface;
  NumberVertices(octree, values, chunks, surface);
  step.Finish();
  return surface;
}

}  // namespace benthic
