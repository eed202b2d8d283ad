#pragma once
// Colour levelling (step 7 of texture.h): the patches' colours made to agree across seams, in two
// passes after Waechter, Moehrle and Goesele ("Let There Be Color!", 2014), in our own form.
//
// 1. Global: an additive correction g per patch vertex and channel (encoded units, what is
//    written), the least-squares solution of
//      sum over seam vertices v, over pairs (i, j) of v's patch vertices:
//          (f_i + g_i - f_j - g_j)^2
//      + 10 sum over the edges (a, b) within each patch: (g_a - g_b)^2
//      + 1e-4 sum of g^2
//    with f_i the colour patch vertex i's view sees at the vertex: the mean of the colours at the
//    vertex and a quarter of the way along each seam edge from it (less noise than one pixel).
//    The first term levels the seams, the second keeps the corrections smooth inside a patch
//    (a patch's colours shift together), the last fixes the free constant. One sparse problem
//    for the whole mesh (a sparse symmetric matrix over the patch vertices, the same for the
//    three channels), solved by Eigen's sparse Cholesky factorisation (SimplicialLDLT, once for
//    the three right-hand sides): on a 330 000-vertex mesh it takes seconds where conjugate
//    gradient needed over a thousand iterations per channel, the corrections being smooth
//    across large patches (what iterative diffusion is slowest at).
// 2. Local blending along seams: at each seam vertex the patches still differ a little; each
//    patch vertex within `blend_width` pixels (along the patch's edges, measured in its view's
//    image) of a seam vertex of its patch takes the residual r = (mean over the vertex's patches
//    of f + g) - (f_i + g_i) of the nearest one, falling linearly to 0 at `blend_width`. So the
//    patches meet at the mean colour at every seam vertex, and the change fades into each.
// The corrections are interpolated over each face (barycentric) in the atlas (texture_atlas.h).
//
// The seam step measures the result: the mean, over seam edges between two patches, of the RGB
// distance between the colours the two sides show at the edge's midpoint (each side's view, with
// its correction there), before levelling and after both passes.
#include <vector>

#include <Eigen/Core>

#include "benthic/core/progress.h"
#include "benthic/texture/face_graph.h"
#include "benthic/texture/patches.h"
#include "benthic/texture/texture_atlas.h"

namespace benthic {

struct LevellingOptions {
  bool global = true;        // pass 1
  double blend_width = 20;   // pass 2, pixels (0: off)
};

struct Levelling {
  std::vector<Eigen::Vector3f> offsets;  // per patch vertex, encoded units
  std::size_t seam_vertices = 0;         // mesh vertices shared by two or more patches
  std::size_t seam_edges = 0;            // measured (between two patches)
  double step_before = 0, step_after = 0;
};

Levelling LevelPatches(const TriangleMesh& mesh, const FaceGeometry& geometry,
                       const FaceGraph& graph, const std::vector<DenseView>& views,
                       const Patches& patches, const ViewImageLoader& load,
                       const TexelColouring& colouring, const LevellingOptions& options,
                       ProgressSink& progress);

}  // namespace benthic
