#pragma once
// The first two steps of the octree isosurface (octree_isosurface.h) for one leaf: the
// iso-segments of the minimal faces that tile its six faces, oriented for this leaf, and the
// loops they close.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "benthic/mesh/linear_octree.h"

namespace benthic {

// A minimal edge, named by its two corners' indices a < b: (a << 32) | b.
using EdgeId = std::uint64_t;
inline std::uint32_t EdgeCornerA(EdgeId e) { return static_cast<std::uint32_t>(e >> 32); }
inline std::uint32_t EdgeCornerB(EdgeId e) { return static_cast<std::uint32_t>(e); }

struct LeafLoops {
  std::vector<EdgeId> vertices;        // the loops' vertices, loop after loop
  std::vector<std::uint32_t> offsets;  // loop k is vertices[offsets[k] .. offsets[k + 1])
  std::size_t Count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

// The octree's corner and internal-node lookups behind small direct-mapped caches: a thread
// walking leaves in Morton order asks for the same corners and neighbours again and again (a
// corner belongs to up to eight leaves, a face to two), and the hash tables' random accesses
// miss the processor's caches. One per thread (not thread-safe).
class OctreeLookup {
 public:
  explicit OctreeLookup(const LinearOctree& octree) : octree_(octree) {}
  const LinearOctree& Octree() const { return octree_; }
  std::uint32_t Corner(const Eigen::Vector3i& grid) {  // kAbsent when no leaf has it
    return Cached(corners_, octree_.corner_index, octree_.corners, MakeCornerKey(grid));
  }
  bool Internal(NodeKey key) {
    return Cached(internal_, octree_.internal_index, octree_.internal, key) != kAbsent;
  }
  static constexpr std::uint32_t kAbsent = SortedKeyIndex::kAbsent;

 private:
  static constexpr int kBits = 12;
  struct Entry {
    std::uint64_t key = ~std::uint64_t{0};
    std::uint32_t value = SortedKeyIndex::kAbsent;
  };
  using Cache = std::array<Entry, 1 << kBits>;
  static std::uint32_t Cached(Cache& cache, const SortedKeyIndex& index,
                              const std::vector<std::uint64_t>& keys, std::uint64_t key) {
    Entry& e = cache[(key * 0x9e3779b97f4a7c15ULL) >> (64 - kBits)];
    if (e.key != key) e = {key, index.Find(keys, key)};
    return e.value;
  }
  const LinearOctree& octree_;
  Cache corners_, internal_;
};

// False when no crossing can reach the leaf's boundary: its corners have one sign and no finer
// node touches it (no corner of another leaf lies on its faces or edges).
bool LeafMayCross(OctreeLookup& lookup, std::span<const float> values, NodeKey leaf);

// The leaf's loops (two or more vertices each), oriented so that a loop's normal (right hand)
// points to positive values. `loops` is cleared first.
void FindLeafLoops(OctreeLookup& lookup, std::span<const float> values, NodeKey leaf,
                   LeafLoops& loops);

}  // namespace benthic
