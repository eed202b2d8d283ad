#pragma once
// The triangulation of least total area of a closed polygon in 3D (dynamic programming over
// its diagonals, O(n^3)), restricted to the diagonals a caller allows. The isosurface uses it on
// the loops it closes in each octree leaf (octree_isosurface.h).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace benthic {

// Appends the triangles (indices into `points`, in the polygon's orientation) of the
// least-area triangulation whose every diagonal (i, j) has allowed[i] & allowed[j] == 0 (a bit
// mask per vertex: two vertices sharing a bit may not be joined). False, with nothing appended,
// when no such triangulation exists or the polygon has more than kMaxTriangulatedPolygon corners.
inline constexpr int kMaxTriangulatedPolygon = 48;
bool TriangulateLeastArea(std::span<const Eigen::Vector3d> points,
                          std::span<const std::uint32_t> masks,
                          std::vector<std::array<int, 3>>& triangles);

}  // namespace benthic
