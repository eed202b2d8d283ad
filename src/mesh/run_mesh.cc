// The benthic-mesh stage: the steps of mesh.h.
#include <algorithm>
#include <filesystem>

#include "benthic/core/atomic_file.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/stage_run.h"
#include "benthic/geometry/ply.h"
#include "benthic/mesh/mesh.h"
#include "benthic/mesh/mesh_input.h"
#include "benthic/mesh/sample_scale.h"
#include "benthic/mesh/vertex_attributes.h"
#include "fssr_method.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string RunComment(StageRunId run) { return "benthic-mesh run " + std::to_string(run.value); }

// True when the last successful mesh run did this work and mesh.ply is the file it wrote.
bool UpToDate(const Project& project, const ToolContext& tool, const std::string& digest,
              const std::string& output) {
  const std::optional<StageRunRow> last = LastSuccessfulRun(project.Db(), tool.run.stage);
  if (!last || !IsUpToDate(*last, tool.run.options_json, digest) || !fs::is_regular_file(output)) {
    return false;
  }
  try {
    const std::vector<std::string> comments = ReadPlyHeader(output).comments;
    return std::find(comments.begin(), comments.end(), RunComment(last->run_id)) != comments.end();
  } catch (const BadInput&) {
    return false;  // not a mesh of ours any more: redo it
  }
}

// Steps 1 and 2 of mesh.h after reading: the scales, the surface and, for Poisson, its trimming.
TriangleMesh Surface(const MeshOptions& o, const ToolContext& tool, PointCloud& cloud,
                     const SampleIndex& index, MeshSummary& s) {
  if (!cloud.HasScales()) {
    cloud.scales = EstimateSampleScales(cloud, index, s.input, tool.progress);
    s.estimated_scales = true;
    std::vector<float> sorted = cloud.scales;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    spdlog::info("mesh: {} has no per-point scale: each point's is the mean distance to its {} "
                 "nearest neighbours (median {:.4g} m)", s.input, kScaleNeighbours,
                 sorted[sorted.size() / 2]);
  }
  TriangleMesh mesh;
  if (o.method == "fssr") {
    FssrOptions fssr = o.fssr;
    fssr.threads = tool.common.threads;
    FssrStats stats;
    mesh = MeshWithFssr(cloud, fssr, tool.progress, stats);
    s.surface_vertices = mesh.vertices.size();
    s.surface_faces = mesh.faces.size();
    return mesh;
  }
  PoissonSurface surface = ReconstructPoisson(cloud, o.poisson, tool.common.threads, tool.progress);
  s.poisson_depth = surface.depth;
  s.surface_vertices = surface.mesh.vertices.size();
  s.surface_faces = surface.mesh.faces.size();
  s.trim = TrimToSamples(surface.mesh, surface.densities, cloud, index, o.trim, surface.cell,
                         tool.progress);
  return std::move(surface.mesh);
}

std::string Message(const MeshSummary& s) {
  std::string m = fmt::format("{}: {} points{} -> {} vertices, {} faces", s.method, s.points,
                              s.estimated_scales ? " (scales from the neighbour spacing)" : "",
                              s.surface_vertices, s.surface_faces);
  if (s.method == "poisson") {
    m += fmt::format(" at depth {}; trimmed {} vertices by density, {} by distance",
                     s.poisson_depth, s.trim.low_density, s.trim.far);
  }
  const CleanStats& c = s.clean;
  m += fmt::format("; cleaned: {} non-manifold faces, {} needles collapsed, {} caps flipped, {} "
                   "thin faces removed, {} vertices split, {} small components ({} faces) removed",
                   c.non_manifold_faces + c.repeated_vertex_faces, c.needles_collapsed,
                   c.caps_flipped, c.thin_faces_removed, c.vertices_split, c.components_removed,
                   c.component_faces_removed);
  if (c.faces_before_decimation > 0) m += fmt::format(", decimated from {} faces", c.faces_before_decimation);
  return m + fmt::format("; wrote {} vertices, {} faces", s.vertices, s.faces);
}

}  // namespace

std::string MeshInputPath(const Project& project, const MeshOptions& o) {
  if (o.points.empty()) return (fs::path(project.Dir()) / "dense" / "fused.ply").string();
  return fs::weakly_canonical(fs::absolute(o.points)).string();
}

std::string MeshInputsDigest(const Project& project, const MeshOptions& o) {
  return Digest().UpdateFileStamp(MeshInputPath(project, o)).Hex();
}

MeshSummary RunMesh(const MeshOptions& o, const ToolContext& tool) {
  Project project = Project::Open(tool.common.project);
  MeshSummary s;
  s.method = o.method;
  s.input = MeshInputPath(project, o);
  const fs::path dir = fs::path(project.Dir()) / "mesh";
  s.output = (dir / "mesh.ply").string();
  const std::string hint = o.points.empty() ? "run benthic-mvs first, or give --points FILE" : "";
  if (!fs::is_regular_file(s.input)) ReadMeshInput(s.input, hint);  // names what is missing
  const std::string digest = MeshInputsDigest(project, o);
  if (!tool.common.force && UpToDate(project, tool, digest, s.output)) {
    s.up_to_date = true;
    return s;
  }
  PointCloud cloud = ReadMeshInput(s.input, hint);
  s.points = cloud.size();
  CheckDirectoryCanBeWritten(dir.string());  // names a file in the way, or a read-only project
  fs::create_directories(dir);
  RecordStageRun(project.Db(), tool.run, digest, [&](StageRunId run) {
    const SampleIndex index(cloud.positions);
    TriangleMesh mesh = Surface(o, tool, cloud, index, s);
    s.clean = CleanMesh(mesh, o.clean, tool.progress);
    if (mesh.faces.empty()) {
      throw BadInput(s.input + ": no surface is left of its " + std::to_string(s.points) +
                     " points after " + (o.method == "poisson" ? "trimming and " : "") +
                     "cleaning (too few or too scattered points? see --trim-distance, "
                     "--trim-density and --min-component-faces)");
    }
    SetVertexNormals(mesh);
    SetAttributesFromSamples(mesh, cloud, index, tool.progress);
    s.vertices = mesh.vertices.size();
    s.faces = mesh.faces.size();
    WriteMeshPly(s.output, mesh, {"benthic-mesh " + o.method + " of " + s.input, RunComment(run)});
    s.message = Message(s);
    return s.message;
  });
  return s;
}

}  // namespace benthic
