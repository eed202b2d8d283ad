#pragma once
// Cleaning a reconstructed mesh, in this order (CleanMesh runs them all):
//   1. faces with a repeated vertex are dropped;
//   2. the faces go into an OpenMesh half-edge mesh, which refuses a face that would make an
//      edge non-manifold (a third face on it, or a second one in the same direction);
//   3. thin faces are repaired: a needle (its shortest edge under `needle_ratio` of its longest)
//      by collapsing that edge, a cap (its height under `needle_ratio` of its longest edge, an
//      angle near 180 degrees) by flipping its longest edge, and one that can be neither (the
//      collapse or flip would break the surface's topology) is removed; a degenerate face (no
//      area) is a needle or a cap of ratio 0;
//   4. non-manifold vertices (two or more fans of faces meeting only at the vertex) are split,
//      one copy per fan;
//   5. connected components (through shared edges) of fewer than `min_component_faces` faces
//      are removed;
//   6. with a face budget, quadric decimation (OpenMesh's Decimater with ModQuadric, and
//      ModNormalFlipping so that no face turns over) to at most `faces` faces, the boundary
//      vertices held in place unless the budget cannot be met with them.
// Vertices that no face uses are dropped. Each remaining vertex keeps its attributes (normal,
// colour, confidence); a split vertex's copies have the original's.
#include <cstddef>

#include "benthic/core/progress.h"
#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct CleanOptions {
  int min_component_faces = 100;  // connected components with fewer faces are removed
  double needle_ratio = 0.05;     // a face thinner than this (shortest edge or height over its
                                  // longest edge) is repaired; 0: none
  int faces = 0;                  // decimate to at most this many faces; 0: no decimation
};

struct CleanStats {
  std::size_t repeated_vertex_faces = 0;  // step 1
  std::size_t non_manifold_faces = 0;     // step 2: refused
  std::size_t needles_collapsed = 0;      // step 3
  std::size_t caps_flipped = 0;
  std::size_t thin_faces_removed = 0;
  std::size_t vertices_split = 0;         // step 4: non-manifold vertices (and after step 6)
  std::size_t components_removed = 0;     // step 5
  std::size_t component_faces_removed = 0;
  std::size_t faces_before_decimation = 0;  // step 6 (0: none ran)
};

CleanStats CleanMesh(TriangleMesh& mesh, const CleanOptions& options,
                     ProgressSink& progress = NoProgress());

// The steps on their own (CleanMesh's, for tests and other callers). Each returns what it did.
std::size_t DropRepeatedVertexFaces(TriangleMesh& mesh);
// Steps 2 and 3 (one OpenMesh mesh): the faces refused, and the thin faces repaired.
struct ThinFaceStats {
  std::size_t refused = 0, collapsed = 0, flipped = 0, removed = 0;
};
ThinFaceStats RepairThinFaces(TriangleMesh& mesh, double needle_ratio);
// Step 4: the non-manifold vertices split.
std::size_t SplitNonManifoldVertices(TriangleMesh& mesh);
// Step 5: the components removed and their faces.
std::pair<std::size_t, std::size_t> RemoveSmallComponents(TriangleMesh& mesh, int min_faces);
// Step 6 (mesh must be manifold: steps 2 to 4 first): decimates to at most `faces` faces.
void DecimateToFaces(TriangleMesh& mesh, int faces);

}  // namespace benthic
