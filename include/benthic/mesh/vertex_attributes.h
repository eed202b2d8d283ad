#pragma once
// The per-vertex attributes of benthic-mesh's output: normals from the faces, colours and (for a
// mesher that gives none) a confidence from the samples near each vertex.
#include "benthic/core/progress.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mesh/sample_index.h"

namespace benthic {

inline constexpr int kColourNeighbours = 4;

// Unit normals, the area-weighted mean of the normals of the faces around each vertex (right-hand
// rule on the faces' vertex order).
void SetVertexNormals(TriangleMesh& mesh);

// Colours (when the cloud has them): the mean of the kColourNeighbours nearest samples' colours,
// weighted by exp(-d^2 / (2 s^2)) for a sample at distance d with scale s (the nearest sample's
// alone when all weights vanish). Confidence, unless the mesh has one (FSSR's): the nearest
// sample's confidence (1 when the cloud has none) times exp(-d^2 / (2 s^2)), so that 1 means a
// vertex on a fully trusted sample and it falls off with the distance to the samples. `index`
// is built on `cloud`'s positions; the cloud has scales.
void SetAttributesFromSamples(TriangleMesh& mesh, const PointCloud& cloud,
                              const SampleIndex& index, ProgressSink& progress = NoProgress());

}  // namespace benthic
