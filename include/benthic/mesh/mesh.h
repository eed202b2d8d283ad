#pragma once
// benthic-mesh: a triangle mesh of the surface from an oriented point cloud (benthic-mvs's
// dense/fused.ply, or any PLY cloud). docs/mesh.md describes it.
//
// The steps, in order:
//   1. the input cloud (mesh_input.h): read and checked (a cloud, not a mesh; points; normals
//      for Poisson), with a per-point scale from the neighbour spacing when it has none
//      (sample_scale.h)
//   2. the surface: screened Poisson through Open3D (poisson.h), trimmed to where there were
//      samples (trim.h); or floating-scale surface reconstruction (fssr.h)
//   3. cleaning (clean.h): faces that would make an edge non-manifold, degenerate and needle
//      faces, non-manifold vertices, small components, and optional quadric decimation to a
//      face budget
//   4. the vertex attributes (vertex_attributes.h): normals from the faces, colours from the
//      nearest samples, a confidence per vertex
//   5. mesh/mesh.ply (binary, metres) written atomically, its header naming the run that wrote
//      it; the run's record holds the method and the counts. A rerun with the same options and
//      input keeps that mesh; --force redoes it.
#include <cstddef>
#include <string>

#include "benthic/core/options.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/mesh/clean.h"
#include "benthic/mesh/fssr.h"
#include "benthic/mesh/poisson.h"
#include "benthic/mesh/trim.h"

namespace benthic {

struct MeshOptions {
  std::string method = "poisson";  // poisson or fssr
  std::string points;              // the input cloud; empty: <project>/dense/fused.ply
  PoissonOptions poisson;
  TrimOptions trim;
  FssrOptions fssr;
  CleanOptions clean;

  void Register(OptionRegistry& registry);
  void Check() const;
};

struct MeshSummary {
  std::string method;
  std::string input;            // the cloud read
  std::string output;           // mesh/mesh.ply
  bool up_to_date = false;      // an earlier run's mesh was kept (nothing else below is set)
  std::size_t points = 0;       // samples in the cloud
  bool estimated_scales = false;  // the cloud had no scale: from its neighbour spacing
  int poisson_depth = 0;        // the octree depth used (poisson)
  std::size_t surface_vertices = 0, surface_faces = 0;  // before trimming and cleaning
  TrimStats trim;
  CleanStats clean;
  std::size_t vertices = 0, faces = 0;  // written
  std::string message;          // the run's recorded outcome: the method and every count
};

MeshSummary RunMesh(const MeshOptions& options, const ToolContext& context);

// The cloud a run with these options reads: --points, else <project>/dense/fused.ply.
std::string MeshInputPath(const Project& project, const MeshOptions& options);

// What a mesh run consumes: the input cloud (its path, size and modification time).
std::string MeshInputsDigest(const Project& project, const MeshOptions& options);

// benthic-mesh as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result).
ToolInfo MeshToolInfo(const MeshOptions& options);

}  // namespace benthic
