#include "corner_signs.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <bit>
#include <functional>
#include <limits>
#include <queue>
#include <cstdint>
#include <vector>

#include "fssr_function.h"
#include "leaf_loops.h"

namespace benthic {
namespace {

// The edges of the leaves (pairs of corner indices, smaller first) with an unreached end.
std::vector<std::uint64_t> UnreachedEdges(const LinearOctree& octree, std::span<const float> weights) {
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (octree.leaves.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<std::uint64_t>> parts(chunks);
  // Corner k of a leaf is at offset (k & 1, k >> 1 & 1, k >> 2); the 12 edges join corners that
  // differ in one bit.
  static constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                        {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    OctreeLookup lookup(octree);
    std::vector<std::uint64_t>& part = parts[c];
    for (std::size_t i = c * kChunk; i < std::min(octree.leaves.size(), (c + 1) * kChunk); ++i) {
      const NodeKey leaf = octree.leaves[i];
      const int side = octree.GridSize(NodeLevel(leaf));
      const Eigen::Vector3i lo = NodeCell(leaf) * side;
      std::uint32_t corner[8];
      bool unreached = false;
      for (int k = 0; k < 8; ++k) {
        corner[k] = lookup.Corner(lo + side * Eigen::Vector3i(k & 1, (k >> 1) & 1, k >> 2));
        unreached |= weights[corner[k]] == 0;
      }
      if (!unreached) continue;
      for (const auto& e : kEdges) {
        const std::uint32_t a = corner[e[0]], b = corner[e[1]];
        if (weights[a] == 0 || weights[b] == 0) part.push_back(std::uint64_t{std::min(a, b)} << 32 | std::max(a, b));
      }
    }
    std::sort(part.begin(), part.end());
    part.erase(std::unique(part.begin(), part.end()), part.end());
  });
  std::vector<std::uint64_t> edges;
  for (auto& part : parts) {
    edges.insert(edges.end(), part.begin(), part.end());
    std::vector<std::uint64_t>().swap(part);
  }
  tbb::parallel_sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Both directions of every edge, by corner: corner c's neighbours are
// neighbours[offsets[c] .. offsets[c + 1]).
void Adjacency(std::size_t n, const std::vector<std::uint64_t>& edges,
               std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& neighbours) {
  offsets.assign(n + 1, 0);
  neighbours.resize(2 * edges.size());
  for (std::uint64_t e : edges) ++offsets[(e >> 32) + 1], ++offsets[static_cast<std::uint32_t>(e) + 1];
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::uint64_t e : edges) {
    const std::uint32_t a = static_cast<std::uint32_t>(e >> 32), b = static_cast<std::uint32_t>(e);
    neighbours[fill[a]++] = b;
    neighbours[fill[b]++] = a;
  }
}

}  // namespace

std::size_t SpreadSigns(const LinearOctree& octree, std::span<const float> weights,
                        std::span<float> values) {
  const std::size_t n = octree.corners.size();
  const std::vector<std::uint64_t> edges = UnreachedEdges(octree, weights);
  std::vector<std::uint32_t> offsets, neighbours;
  Adjacency(n, edges, offsets, neighbours);
  auto position = [&](std::uint32_t c) { return Eigen::Vector3f(UnMorton3(octree.corners[c]).cast<float>()); };
  // Dijkstra from every unreached corner with a sign (a sample near). A queue entry is the
  // distance's bits (a non-negative float orders as its bits) above the corner's index.
  constexpr float kFar = std::numeric_limits<float>::infinity();
  std::vector<float> distance(n, kFar);
  std::vector<std::int8_t> sign(n, 0);
  std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> queue;
  for (std::uint32_t c = 0; c < n; ++c) {
    if (weights[c] > 0 || values[c] == 0 || offsets[c] == offsets[c + 1]) continue;
    distance[c] = 0;
    sign[c] = values[c] < 0 ? -1 : 1;
    queue.push(c);
  }
  while (!queue.empty()) {
    const std::uint64_t top = queue.top();
    queue.pop();
    const std::uint32_t c = static_cast<std::uint32_t>(top);
    const float d = std::bit_cast<float>(static_cast<std::uint32_t>(top >> 32));
    if (d > distance[c]) continue;  // a stale entry
    for (std::uint32_t k = offsets[c]; k < offsets[c + 1]; ++k) {
      const std::uint32_t next = neighbours[k];
      if (weights[next] > 0) continue;
      const float through = d + (position(next) - position(c)).norm();
      if (!(through < distance[next])) continue;
      distance[next] = through;
      sign[next] = sign[c];
      queue.push(std::uint64_t{std::bit_cast<std::uint32_t>(through)} << 32 | next);
    }
  }
  std::size_t unreached = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (weights[i] > 0) continue;
    ++unreached;
    if (values[i] == 0) values[i] = sign[i] < 0 ? -kUnreachedSide : kUnreachedSide;
  }
  return unreached;
}

}  // namespace benthic
