#pragma once
// Patches (step 6 of texture.h): the connected groups of faces (through shared edges) that
// view selection gave the same view, each textured from that view's image as one chart, and
// the seams between them.
//
// Each patch has its own copy of the vertices of its faces (a "patch vertex"): where two
// patches meet, a mesh vertex is one patch vertex in each, with its own texture coordinate and
// its own colour correction (levelling.h).
#include <vector>

#include "benthic/geometry/triangle_mesh.h"
#include "benthic/texture/face_graph.h"

namespace benthic {

struct Patch {
  int view = -1;
  std::vector<int> faces;  // ascending
};

struct PatchVertex {
  int patch = -1;
  int vertex = -1;  // the mesh vertex
};

struct Patches {
  std::vector<Patch> patches;
  std::vector<int> face_patch;              // per face: its patch, -1 untextured
  std::vector<PatchVertex> vertices;        // every patch's vertices, patch by patch
  std::vector<int> corners;                 // per face corner (3 per face): its patch vertex, -1
  std::vector<int> seam_edges;              // FaceGraph edges between two patches (or a patch
                                            // and an untextured face)
};

// `labels` per face: a view, or -1 for a face without one (no patch).
Patches BuildPatches(const TriangleMesh& mesh, const FaceGraph& graph, const std::vector<int>& labels);

}  // namespace benthic
