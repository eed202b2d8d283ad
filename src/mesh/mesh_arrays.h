#pragma once
// Reindexing a TriangleMesh's vertices with their attributes, for the cleaning steps (clean.h).
#include <vector>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

// Vertex i becomes the old vertex origin[i], with its normal, colour and confidence; the faces
// must already use the new indices.
void GatherVertices(TriangleMesh& mesh, const std::vector<int>& origin);

// Drops the vertices that no face uses, renumbering the faces.
void DropUnusedVertices(TriangleMesh& mesh);

}  // namespace benthic
