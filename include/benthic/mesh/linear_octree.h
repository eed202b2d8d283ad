#pragma once
// A linear octree: the nodes of an octree over a cube held as sorted arrays of locational codes
// (a node's level and its integer cell coordinates, bit-interleaved in Morton order) instead of
// linked nodes, with the corners of its leaves on the finest grid and hash indices over both.
// Every internal node has all eight children, so the leaves tile the cube. FSSR builds one from
// the node of each sample at its level (fssr.h); octree_isosurface.h extracts a zero set on it.
//
// Keys. A node at level l (0 = the root) with cell coordinates 0 <= x, y, z < 2^l has the key
// (1 << 3l) | Morton(x, y, z): keys sort by level, then in Morton order within a level, and a
// parent's key is its child's shifted right by 3. A corner on the grid of the finest level
// `depth` (0 <= X, Y, Z <= 2^depth; a node corner at level l is its cell corner times
// 2^(depth - l)) has the key Morton(X, Y, Z); corners of nodes of every size sort in Morton order.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace benthic {

// The deepest level: corner coordinates 0..2^20 take 21 bits, three of them 63.
inline constexpr int kMaxOctreeLevel = 20;

using NodeKey = std::uint64_t;
using CornerKey = std::uint64_t;

// Interleaves the low 21 bits of x, y, z (x in bit 0) and back.
std::uint64_t Morton3(std::uint32_t x, std::uint32_t y, std::uint32_t z);
Eigen::Vector3i UnMorton3(std::uint64_t code);

inline NodeKey MakeNodeKey(int level, const Eigen::Vector3i& cell) {
  return (NodeKey{1} << (3 * level)) | Morton3(cell.x(), cell.y(), cell.z());
}
int NodeLevel(NodeKey key);
inline Eigen::Vector3i NodeCell(NodeKey key) {
  return UnMorton3(key & ~(NodeKey{1} << (3 * NodeLevel(key))));
}
inline CornerKey MakeCornerKey(const Eigen::Vector3i& grid) {
  return Morton3(grid.x(), grid.y(), grid.z());
}

// An index over a sorted array of distinct keys (any value but ~0): the keys are grouped into
// bricks by their bits above `shift` (for Morton codes a cube of 2^(shift/3) cells a side), a
// small hash table gives each brick's range of the array, and bisection finds the key in it.
// It holds no copy of the keys (Find takes the array it was built from) and a few bytes per
// brick, and lookups of nearby keys touch nearby memory. Lookups are safe from any number of
// threads.
class SortedKeyIndex {
 public:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  SortedKeyIndex() = default;
  SortedKeyIndex(std::span<const std::uint64_t> sorted_keys, int shift);
  // The position of `key` in `keys` (the array given to the constructor), or kAbsent.
  std::uint32_t Find(std::span<const std::uint64_t> keys, std::uint64_t key) const;
  std::size_t Bytes() const { return slots_.size() * sizeof(Slot) + begin_.size() * sizeof(std::uint32_t); }

 private:
  struct Slot {
    std::uint64_t brick = ~std::uint64_t{0};  // ~0: empty
    std::uint32_t index = 0;                  // the brick's position in begin_
  };
  int shift_ = 12;
  std::vector<Slot> slots_;           // open addressing, linear probing
  std::uint64_t mask_ = 0;
  std::vector<std::uint32_t> begin_;  // brick k holds keys [begin_[k], begin_[k + 1])
};

struct LinearOctree {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the cube's lowest corner, metres
  double size = 1;                                   // the cube's side, metres
  int depth = 0;                                     // the finest level of a node
  std::vector<NodeKey> internal;                     // sorted
  std::vector<NodeKey> leaves;                       // sorted
  std::vector<CornerKey> corners;                    // sorted: each corner of each leaf once
  SortedKeyIndex internal_index;                     // over `internal`
  SortedKeyIndex corner_index;                       // over `corners`

  std::size_t NodeCount() const { return internal.size() + leaves.size(); }
  // The side of a node at `level` in finest-grid units and in metres.
  int GridSize(int level) const { return 1 << (depth - level); }
  double NodeSize(int level) const { return size / (1 << level); }
  // A node's lowest corner on the finest grid.
  Eigen::Vector3i GridOrigin(NodeKey key) const { return NodeCell(key) * GridSize(NodeLevel(key)); }
  // The position of a finest-grid point, metres.
  Eigen::Vector3d Position(const Eigen::Vector3i& grid) const {
    return origin + grid.cast<double>() * (size / (1 << depth));
  }
  // The corner's index in `corners`, SortedKeyIndex::kAbsent when no leaf has it.
  std::uint32_t FindCorner(const Eigen::Vector3i& grid) const {
    return corner_index.Find(corners, MakeCornerKey(grid));
  }
  bool IsInternal(NodeKey key) const {
    return internal_index.Find(internal, key) != SortedKeyIndex::kAbsent;
  }
  std::size_t Bytes() const;  // memory held
};

// The octree over the cube (`origin`, `size`) that holds every node in `nodes` (any levels up to
// kMaxOctreeLevel, repeats allowed; the root when empty) and all their ancestors, each internal
// node with its eight children; `depth` is the finest level in `nodes`. Runs on oneTBB.
LinearOctree BuildLinearOctree(const Eigen::Vector3d& origin, double size,
                               std::vector<NodeKey> nodes);

}  // namespace benthic
