// benthic-mesh's options (mesh.h).
#include <string>

#include "benthic/core/error.h"
#include "benthic/mesh/mesh.h"

namespace benthic {

void MeshOptions::Register(OptionRegistry& r) {
  r.AddChoice("method", &method, {"poisson", "fssr"},
              "poisson: screened Poisson (smooth, closed, then trimmed to the samples); fssr: "
              "floating-scale surface reconstruction (open, keeps each sample's scale)");
  r.Add("points", &points,
        "the oriented point cloud to mesh (PLY with normals; a per-point scale, confidence and "
        "colour are used when present); empty: <project>/dense/fused.ply from benthic-mvs");
  r.Add("depth", &poisson.depth,
        "poisson: the octree's depth (its finest cells are the reconstruction cube / 2^depth); "
        "0: the depth whose finest cells match the samples' median scale")
      .Range(0, 16);
  r.Add("poisson-scale", &poisson.scale,
        "poisson: the reconstruction cube's size over the samples' bounding cube")
      .Range(1, 4);
  r.Add("linear-fit", &poisson.linear_fit,
        "poisson: place the vertices by linear interpolation of the implicit function");
  r.Add("trim-density", &trim.density,
        "poisson: remove vertices whose sample density is lower than the median vertex's by "
        "more than this (Kazhdan's density, in octree levels: +1 is about 4 times the samples "
        "per area); 0: no density trimming")
      .Range(0, 16);
  r.Add("trim-distance", &trim.distance,
        "poisson: remove vertices farther from their nearest sample than this many times that "
        "sample's scale (or the finest octree cell, when that is larger); 0: no distance "
        "trimming")
      .Range(0, 1000);
  r.Add("scale-factor", &fssr.scale_factor,
        "fssr: multiplies every sample's scale (metres) before it is inserted")
      .Above(0)
      .AtMost(100);
  r.Add("min-confidence", &fssr.min_confidence,
        "fssr: faces with a vertex of lower confidence (summed sample weight) are removed")
      .Range(0, 1e6);
  r.Add("min-component-faces", &clean.min_component_faces,
        "connected pieces of the mesh with fewer faces are removed (0: keep all)")
      .Range(0, 1000000000);
  r.Add("needle-ratio", &clean.needle_ratio,
        "faces thinner than this (shortest edge, or height, over the longest edge) are "
        "repaired: collapsed, flipped or removed (0: none)")
      .Range(0, 0.5);
  r.Add("faces", &clean.faces,
        "quadric decimation to at most this many faces (0: no decimation)")
      .Range(0, 2000000000);
}

void MeshOptions::Check() const {
  if (poisson.depth == 1) {
    throw BadInput("--depth 1: must be 0 (automatic) or from 2 to 16 (Open3D's Poisson needs 2)");
  }
  if (clean.faces > 0 && clean.faces < 4) {
    throw BadInput("--faces " + std::to_string(clean.faces) + ": must be 0 (no decimation) or at "
                   "least 4 (a closed surface needs 4 faces)");
  }
}

}  // namespace benthic
