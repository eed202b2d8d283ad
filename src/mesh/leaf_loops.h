#pragma once
// The first two steps of the octree isosurface (octree_isosurface.h) for one leaf: the
// iso-segments of the minimal faces that tile its six faces, oriented for this leaf, and the
// loops they close.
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

// False when no crossing can reach the leaf's boundary: its corners have one sign and no finer
// node touches it (no corner of another leaf lies on its faces or edges).
bool LeafMayCross(const LinearOctree& octree, std::span<const float> values, NodeKey leaf);

// The leaf's loops (two or more vertices each), oriented so that a loop's normal (right hand)
// points to positive values. `loops` is cleared first.
void FindLeafLoops(const LinearOctree& octree, std::span<const float> values, NodeKey leaf,
                   LeafLoops& loops);

}  // namespace benthic
