#include "leaf_loops.h"

#include <algorithm>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// A minimal face: the axis of its normal, its lowest corner and its side on the finest grid.
struct Face {
  int axis = 0;
  Eigen::Vector3i lo;
  int length = 1;
};

struct Crossing {
  EdgeId edge = 0;
  bool enters = false;  // from inside to outside, going round the face's boundary
};

struct Segment {
  EdgeId from = 0, to = 0;
};

Eigen::Vector3i Unit(int axis, int length = 1) {
  Eigen::Vector3i u = Eigen::Vector3i::Zero();
  u[axis] = length;
  return u;
}

std::uint32_t CornerAt(OctreeLookup& lookup, const Eigen::Vector3i& grid) {
  const std::uint32_t index = lookup.Corner(grid);
  Ensure(index != OctreeLookup::kAbsent, "octree isosurface: a leaf's corner is not in the octree");
  return index;
}

// The faces of the subdivided node `cell` (at `level`) that touch the plane of its side
// `near_bit` (0: low, 1: high), down to its leaves.
void AppendDescendantFaces(OctreeLookup& lookup, int level, const Eigen::Vector3i& cell,
                           int axis, int near_bit, std::vector<Face>& faces) {
  const LinearOctree& octree = lookup.Octree();
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3i child = 2 * cell;
    child[axis] += near_bit;
    child[u] += k & 1;
    child[v] += k >> 1;
    if (lookup.Internal(MakeNodeKey(level + 1, child))) {
      AppendDescendantFaces(lookup, level + 1, child, axis, near_bit, faces);
      continue;
    }
    Face face{axis, child * octree.GridSize(level + 1), octree.GridSize(level + 1)};
    face.lo[axis] += near_bit * face.length;
    faces.push_back(face);
  }
}

// The minimal faces that tile the leaf's face on `axis`, low (side 0) or high (side 1).
void AppendMinimalFaces(OctreeLookup& lookup, int level, const Eigen::Vector3i& cell,
                        int axis, int side, std::vector<Face>& faces) {
  const LinearOctree& octree = lookup.Octree();
  Eigen::Vector3i neighbour = cell;
  neighbour[axis] += side ? 1 : -1;
  const bool inside_cube = neighbour[axis] >= 0 && neighbour[axis] < (1 << level);
  if (inside_cube && lookup.Internal(MakeNodeKey(level, neighbour))) {
    AppendDescendantFaces(lookup, level, neighbour, axis, side ? 0 : 1, faces);
    return;
  }
  Face face{axis, cell * octree.GridSize(level), octree.GridSize(level)};
  face.lo[axis] += side * face.length;
  faces.push_back(face);
}

// Appends the corners strictly between a and b on their line (in order from a), found by
// halving: a corner inside an edge of a leaf implies one at its midpoint.
void AppendInterior(OctreeLookup& lookup, const Eigen::Vector3i& a, const Eigen::Vector3i& b,
                    std::vector<std::uint32_t>& points) {
  if ((b - a).cwiseAbs().sum() < 2) return;
  const Eigen::Vector3i mid = (a + b) / 2;
  const std::uint32_t index = lookup.Corner(mid);
  if (index == OctreeLookup::kAbsent) return;
  AppendInterior(lookup, a, mid, points);
  points.push_back(index);
  AppendInterior(lookup, mid, b, points);
}

// The face's sign changes going round its boundary counter-clockwise seen from +axis.
void FaceCrossings(OctreeLookup& lookup, std::span<const float> values, const Face& face,
                   std::vector<std::uint32_t>& points, std::vector<Crossing>& crossings) {
  const int u = (face.axis + 1) % 3, v = (face.axis + 2) % 3;
  const Eigen::Vector3i c[4] = {face.lo, face.lo + Unit(u, face.length),
                                face.lo + Unit(u, face.length) + Unit(v, face.length),
                                face.lo + Unit(v, face.length)};
  points.clear();
  for (int k = 0; k < 4; ++k) {
    points.push_back(CornerAt(lookup, c[k]));
    AppendInterior(lookup, c[k], c[(k + 1) % 4], points);
  }
  crossings.clear();
  for (std::size_t j = 0; j < points.size(); ++j) {
    const std::uint32_t a = points[j], b = points[(j + 1) % points.size()];
    const bool a_in = values[a] < 0, b_in = values[b] < 0;
    if (a_in == b_in) continue;
    const EdgeId edge = (EdgeId{std::min(a, b)} << 32) | std::max(a, b);
    crossings.push_back({edge, a_in});
  }
}

// Joins each crossing into the outside to the next crossing (out of it) and orients the segment
// for a leaf on the face's low side (the face's normal is the leaf's outward one: the outside
// on the segment's left seen from outside) or high side (reversed).
void AppendSegments(std::span<const Crossing> crossings, bool leaf_below,
                    std::vector<Segment>& segments) {
  const std::size_t n = crossings.size();
  if (n == 0) return;
  std::size_t first = 0;
  while (!crossings[first].enters) ++first;
  for (std::size_t m = 0; m < n; m += 2) {
    const EdgeId enter = crossings[(first + m) % n].edge;
    const EdgeId leave = crossings[(first + m + 1) % n].edge;
    segments.push_back(leaf_below ? Segment{leave, enter} : Segment{enter, leave});
  }
}

// Chains the leaf's segments (each vertex starts one and ends one) into loops.
void ChainLoops(std::vector<Segment>& segments, LeafLoops& loops) {
  std::sort(segments.begin(), segments.end(),
            [](const Segment& a, const Segment& b) { return a.from < b.from; });
  for (std::size_t i = 1; i < segments.size(); ++i) {
    Ensure(segments[i].from != segments[i - 1].from,
           "octree isosurface: a leaf's iso-segments do not form loops");
  }
  thread_local std::vector<char> used;
  used.assign(segments.size(), 0);
  for (std::size_t start = 0; start < segments.size(); ++start) {
    if (used[start]) continue;
    std::size_t at = start;
    do {
      used[at] = 1;
      loops.vertices.push_back(segments[at].from);
      const EdgeId next = segments[at].to;
      auto it = std::lower_bound(segments.begin(), segments.end(), next,
                                 [](const Segment& s, EdgeId e) { return s.from < e; });
      Ensure(it != segments.end() && it->from == next,
             "octree isosurface: a leaf's iso-segments do not close");
      at = static_cast<std::size_t>(it - segments.begin());
    } while (at != start);
    loops.offsets.push_back(static_cast<std::uint32_t>(loops.vertices.size()));
  }
}

}  // namespace

bool LeafMayCross(OctreeLookup& lookup, std::span<const float> values, NodeKey leaf) {
  const LinearOctree& octree = lookup.Octree();
  const int level = NodeLevel(leaf), side = octree.GridSize(level);
  const Eigen::Vector3i cell = NodeCell(leaf), lo = cell * side;
  const bool first_in = values[CornerAt(lookup, lo)] < 0;
  for (int k = 1; k < 8; ++k) {
    const Eigen::Vector3i corner = lo + side * Eigen::Vector3i(k & 1, (k >> 1) & 1, k >> 2);
    if ((values[CornerAt(lookup, corner)] < 0) != first_in) return true;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int step : {-1, 1}) {
      Eigen::Vector3i neighbour = cell;
      neighbour[axis] += step;
      if (neighbour[axis] < 0 || neighbour[axis] >= (1 << level)) continue;
      if (lookup.Internal(MakeNodeKey(level, neighbour))) return true;
    }
  }
  if (side < 2) return false;
  for (int axis = 0; axis < 3; ++axis) {  // the midpoints of the 4 edges along each axis
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3i mid = lo + Unit(axis, side / 2) + Unit(u, (k & 1) * side) +
                                  Unit(v, (k >> 1) * side);
      if (lookup.Corner(mid) != OctreeLookup::kAbsent) return true;
    }
  }
  return false;
}

void FindLeafLoops(OctreeLookup& lookup, std::span<const float> values, NodeKey leaf,
                   LeafLoops& loops) {
  thread_local std::vector<Face> faces;
  thread_local std::vector<std::uint32_t> points;
  thread_local std::vector<Crossing> crossings;
  thread_local std::vector<Segment> segments;
  faces.clear();
  segments.clear();
  const int level = NodeLevel(leaf);
  const Eigen::Vector3i cell = NodeCell(leaf);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const std::size_t before = faces.size();
      AppendMinimalFaces(lookup, level, cell, axis, side, faces);
      for (std::size_t f = before; f < faces.size(); ++f) {
        FaceCrossings(lookup, values, faces[f], points, crossings);
        AppendSegments(crossings, side == 1, segments);
      }
    }
  }
  loops.vertices.clear();
  loops.offsets.assign(1, 0);
  ChainLoops(segments, loops);
}

}  // namespace benthic
