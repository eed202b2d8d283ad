#include "benthic/mesh/linear_octree.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <bit>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// Bricks of 16 x 16 x 16 cells: a few hundred corners of a surface each.
constexpr int kBrickShift = 12;

std::uint64_t Spread21(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

std::uint32_t Compact21(std::uint64_t v) {
  v &= 0x1249249249249249ULL;
  v = (v ^ (v >> 2)) & 0x10c30c30c30c30c3ULL;
  v = (v ^ (v >> 4)) & 0x100f00f00f00f00fULL;
  v = (v ^ (v >> 8)) & 0x1f0000ff0000ffULL;
  v = (v ^ (v >> 16)) & 0x1f00000000ffffULL;
  v = (v ^ (v >> 32)) & 0x1fffffULL;
  return static_cast<std::uint32_t>(v);
}

std::uint64_t Hash(std::uint64_t key) {  // a 64-bit finaliser (xorshift-multiply)
  key ^= key >> 31;
  key *= 0x7fb5d329728ea185ULL;
  key ^= key >> 27;
  key *= 0x81dadef4bc2dd44dULL;
  return key ^ (key >> 33);
}

void SortUnique(std::vector<std::uint64_t>& keys) {
  tbb::parallel_sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

// The parents of the sorted keys `a` and `b` (one level), sorted and distinct.
std::vector<NodeKey> Parents(std::span<const NodeKey> a, std::span<const NodeKey> b) {
  std::vector<NodeKey> merged(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), merged.begin());
  for (NodeKey& k : merged) k >>= 3;
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  return merged;
}

// The children of the sorted internal nodes `parents` that are not in the sorted `internal`.
void AppendLeafChildren(std::span<const NodeKey> parents, std::span<const NodeKey> internal,
                        std::vector<NodeKey>& leaves) {
  auto next_internal = internal.begin();
  for (NodeKey parent : parents) {
    for (NodeKey child = parent << 3; child < (parent << 3) + 8; ++child) {
      while (next_internal != internal.end() && *next_internal < child) ++next_internal;
      if (next_internal == internal.end() || *next_internal != child) leaves.push_back(child);
    }
  }
}

// Every corner of every leaf, once, sorted. Chunks of leaves (neighbours in Morton order share
// most corners) are reduced on their own first, which keeps the peak near the result's size.
std::vector<CornerKey> LeafCorners(const LinearOctree& octree) {
  constexpr std::size_t kChunk = 1 << 14;
  const std::size_t chunks = (octree.leaves.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<CornerKey>> parts(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    const std::size_t begin = c * kChunk, end = std::min(begin + kChunk, octree.leaves.size());
    std::vector<CornerKey>& part = parts[c];
    part.reserve(8 * (end - begin));
    for (std::size_t i = begin; i < end; ++i) {
      const NodeKey leaf = octree.leaves[i];
      const Eigen::Vector3i lo = octree.GridOrigin(leaf);
      const int side = octree.GridSize(NodeLevel(leaf));
      for (int k = 0; k < 8; ++k) {
        part.push_back(MakeCornerKey(lo + side * Eigen::Vector3i(k & 1, (k >> 1) & 1, k >> 2)));
      }
    }
    std::sort(part.begin(), part.end());
    part.erase(std::unique(part.begin(), part.end()), part.end());
  });
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  std::vector<CornerKey> corners;
  corners.reserve(total);
  for (auto& part : parts) {
    corners.insert(corners.end(), part.begin(), part.end());
    std::vector<CornerKey>().swap(part);
  }
  SortUnique(corners);
  return corners;
}

}  // namespace

std::uint64_t Morton3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return Spread21(x) | Spread21(y) << 1 | Spread21(z) << 2;
}

Eigen::Vector3i UnMorton3(std::uint64_t code) {
  return Eigen::Vector3i(static_cast<int>(Compact21(code)), static_cast<int>(Compact21(code >> 1)),
                         static_cast<int>(Compact21(code >> 2)));
}

int NodeLevel(NodeKey key) { return (63 - std::countl_zero(key)) / 3; }

SortedKeyIndex::SortedKeyIndex(std::span<const std::uint64_t> keys, int shift) : shift_(shift) {
  Ensure(keys.size() < kAbsent, "SortedKeyIndex: too many keys");
  std::vector<std::uint64_t> bricks;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::uint64_t brick = keys[i] >> shift_;
    if (bricks.empty() || bricks.back() != brick) {
      bricks.push_back(brick);
      begin_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  begin_.push_back(static_cast<std::uint32_t>(keys.size()));
  const std::uint64_t capacity = std::max<std::uint64_t>(16, std::bit_ceil(2 * bricks.size()));
  slots_.assign(capacity, Slot{});
  mask_ = capacity - 1;
  for (std::size_t k = 0; k < bricks.size(); ++k) {
    std::uint64_t slot = Hash(bricks[k]) & mask_;
    while (slots_[slot].brick != ~std::uint64_t{0}) slot = (slot + 1) & mask_;
    slots_[slot] = {bricks[k], static_cast<std::uint32_t>(k)};
  }
}

std::uint32_t SortedKeyIndex::Find(std::span<const std::uint64_t> keys, std::uint64_t key) const {
  if (slots_.empty()) return kAbsent;
  const std::uint64_t brick = key >> shift_;
  for (std::uint64_t slot = Hash(brick) & mask_;; slot = (slot + 1) & mask_) {
    const Slot& held = slots_[slot];
    if (held.brick == ~std::uint64_t{0}) return kAbsent;
    if (held.brick != brick) continue;
    const auto begin = keys.begin() + begin_[held.index], end = keys.begin() + begin_[held.index + 1];
    const auto it = std::lower_bound(begin, end, key);
    return it != end && *it == key ? static_cast<std::uint32_t>(it - keys.begin()) : kAbsent;
  }
}

std::size_t LinearOctree::Bytes() const {
  return (internal.capacity() + leaves.capacity() + corners.capacity()) * sizeof(std::uint64_t) +
         internal_index.Bytes() + corner_index.Bytes();
}

LinearOctree BuildLinearOctree(const Eigen::Vector3d& origin, double size,
                               std::vector<NodeKey> nodes) {
  Ensure(size > 0, "BuildLinearOctree: the cube's size must be positive");
  LinearOctree octree;
  octree.origin = origin;
  octree.size = size;
  SortUnique(nodes);
  if (nodes.empty()) nodes.push_back(1);
  octree.depth = NodeLevel(nodes.back());
  Ensure(octree.depth <= kMaxOctreeLevel, "BuildLinearOctree: a node is deeper than the maximum level");
  // The nodes given and the internal nodes, per level (both sorted).
  std::vector<std::span<const NodeKey>> given(octree.depth + 1);
  for (auto it = nodes.begin(); it != nodes.end();) {
    const int level = NodeLevel(*it);
    auto end = std::upper_bound(it, nodes.end(), (NodeKey{1} << (3 * level + 3)) - 1);
    given[level] = std::span<const NodeKey>(&*it, static_cast<std::size_t>(end - it));
    it = end;
  }
  std::vector<std::vector<NodeKey>> internal(octree.depth + 1);
  for (int level = octree.depth; level >= 1; --level) {
    internal[level - 1] = Parents(given[level], internal[level]);
  }
  for (int level = 0; level <= octree.depth; ++level) {
    octree.internal.insert(octree.internal.end(), internal[level].begin(), internal[level].end());
    if (level == 0 && internal[0].empty()) octree.leaves.push_back(1);
    if (level < octree.depth) AppendLeafChildren(internal[level], internal[level + 1], octree.leaves);
  }
  octree.internal_index = SortedKeyIndex(octree.internal, kBrickShift);
  octree.corners = LeafCorners(octree);
  octree.corner_index = SortedKeyIndex(octree.corners, kBrickShift);
  return octree;
}

}  // namespace benthic
