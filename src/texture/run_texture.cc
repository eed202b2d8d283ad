// The benthic-texture stage: the steps of texture.h.
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "benthic/core/atomic_file.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/stage_run.h"
#include "benthic/core/version.h"
#include "benthic/texture/face_graph.h"
#include "benthic/texture/levelling.h"
#include "benthic/texture/observations.h"
#include "benthic/texture/patches.h"
#include "benthic/texture/photo_consistency.h"
#include "benthic/texture/texture.h"
#include "benthic/texture/texture_output.h"
#include "benthic/texture/view_selection.h"
#include "benthic/texture/water_fit.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string MeshPathOf(const Project& project, const TextureOptions& o) {
  return o.mesh.empty() ? (fs::path(project.Dir()) / "mesh" / "mesh.ply").string() : o.mesh;
}

ObservationOptions ObservationOptionsOf(const TextureOptions& o) {
  ObservationOptions obs;
  obs.data_term = o.data_term;
  obs.max_view_angle_deg = o.max_view_angle_deg;
  obs.max_views = o.max_views;
  obs.fit_faces = o.water != "none" ? o.fit_faces : 0;
  obs.gamma = o.gamma;
  return obs;
}

nlohmann::json ReportJson(const TextureResult& r, const std::string& options_json) {
  const TextureSummary& s = r.summary;
  nlohmann::json j;
  j["format"] = "benthic-texture-report";
  j["version"] = kTextureReportVersion;
  j["benthic_version"] = kVersion;
  j["faces"] = s.faces;
  j["textured_faces"] = s.textured_faces;
  j["patches"] = s.patches;
  j["textures"] = s.atlases;
  j["rejected_views"] = s.rejected_views;
  j["seam_step"] = {{"before_levelling", s.seam_step_before}, {"after", s.seam_step_after}};
  j["water"] = {{"mode", r.water.mode},
                {"attenuation_per_m", r.water.attenuation},
                {"veiling_light", r.water.veiling},
                {"scale", r.water.scale},
                {"fit_observations", s.fit_observations},
                {"fit_residual", s.fit_residual}};
  nlohmann::json falloff = nlohmann::json::array();
  for (std::size_t v = 0; v < r.falloff.size(); ++v) {
    falloff.push_back({{"view", v}, {"degree", r.falloff[v].degree},
                       {"log_gain", r.falloff[v].log_gain},
                       {"coefficients", r.falloff[v].coefficients}});
  }
  j["falloff"] = falloff;
  j["options"] = options_json.empty() ? nlohmann::json() : nlohmann::json::parse(options_json);
  return j;
}

// Step 2 and 3: the views of each face, outliers dropped. BadInput when no view sees a face.
FaceObservations ObserveAndCheck(const TriangleMesh& mesh, const std::string& mesh_name,
                                 const FaceGeometry& geometry, const std::vector<DenseView>& views,
                                 const ViewImageLoader& load, const TextureOptions& o,
                                 ProgressSink& progress, TextureSummary& s) {
  FaceObservations observations =
      ObserveFaces(mesh, geometry, views, load, ObservationOptionsOf(o), progress);
  if (observations.visible_pairs == 0) {
    throw BadInput(mesh_name + ": none of the mesh's " + std::to_string(mesh.faces.size()) +
                   " faces is seen by any of the model's " + std::to_string(views.size()) +
                   " cameras: is the mesh in the model's frame (the same survey, the same "
                   "units)?");
  }
  spdlog::info("texture: {} (face, view) pairs visible over {} faces and {} views",
               observations.visible_pairs, mesh.faces.size(), views.size());
  if (o.consistency) {
    ConsistencyOptions c;
    c.tolerance_factor = o.consistency_tolerance;
    s.rejected_views = RejectInconsistentViews(observations, c);
  }
  return observations;
}

// Each view's lights in the world (none: a light at each camera).
std::vector<ViewLights> ViewLightsOf(const TextureOptions& o, const std::vector<DenseView>& views,
                                     const std::vector<Rigid3d>& world_from_rig) {
  std::vector<ViewLights> lights;
  const RigLights rig = o.Lights();
  if (rig.positions.empty()) return lights;
  for (std::size_t v = 0; v < views.size(); ++v) {
    lights.push_back(LightsOfView(rig, world_from_rig.empty() ? views[v].cam_from_world.Inverse()
                                                              : world_from_rig[v]));
  }
  return lights;
}

// Step 4: the water model, given or fitted, its falloff and the brightness gain.
void FitTheWater(const TextureOptions& o, const FaceObservations& observations,
                 const FaceGeometry& geometry, const std::vector<DenseView>& views,
                 const std::vector<ViewLights>& lights, TextureResult& result) {
  WaterCompensation start;
  if (o.water == "model") {
    start = ModelWater(o);
  } else {
    start.mode = "estimate";
  }
  WaterFitOptions wf;
  wf.falloff_degree = o.falloff_degree;
  wf.gamma = o.gamma;
  wf.fit_water = o.water == "estimate";
  const WaterFit fit = FitWater(observations, geometry, views, lights, start, wf);
  result.water = fit.water;
  result.falloff = fit.falloff;
  TexelColouring colouring;
  colouring.gamma = o.gamma;
  colouring.falloff = &result.falloff;
  colouring.lights = lights.empty() ? nullptr : &lights;
  result.water.scale = BrightnessScale(observations, geometry, views, result.water, colouring);
  result.summary.fit_observations = fit.observations;
  result.summary.fit_residual = fit.residual;
  spdlog::info("texture: water {} ({} observations of {} faces, residual {:.4f}); brightness "
               "scale {:.3f}", result.water.Describe(), fit.observations, fit.faces, fit.residual,
               result.water.scale);
}

// Steps 5 and 6: a view per face, and the patches.
Patches SelectViewsAndGroup(const TriangleMesh& mesh, const FaceGraph& graph,
                            const FaceObservations& observations, std::size_t views,
                            const TextureOptions& o, TextureSummary& s) {
  ViewSelectionOptions vs;
  vs.smoothness = o.smoothness;
  vs.max_views = o.max_views;
  const ViewSelection selection = SelectViews(observations, graph, static_cast<int>(views), vs);
  spdlog::info("texture: view selection in {} sweeps, {} faces without a view", selection.sweeps,
               selection.untextured);
  Patches patches = BuildPatches(mesh, graph, selection.labels);
  s.patches = patches.patches.size();
  s.textured_faces = s.faces - selection.untextured;
  return patches;
}

// Step 7, with the seam steps in the summary and the log.
Levelling LevelAndLog(const TriangleMesh& mesh, const FaceGeometry& geometry,
                      const FaceGraph& graph, const std::vector<DenseView>& views,
                      const Patches& patches, const ViewImageLoader& load,
                      const TexelColouring& colouring, const TextureOptions& o,
                      ProgressSink& progress, TextureSummary& s) {
  LevellingOptions lv;
  lv.global = o.levelling;
  lv.blend_width = o.blend_width;
  Levelling levelling =
      LevelPatches(mesh, geometry, graph, views, patches, load, colouring, lv, progress);
  s.seam_step_before = levelling.step_before;
  s.seam_step_after = levelling.step_after;
  spdlog::info("texture: {} seam vertices; mean colour step across {} seam edges {:.4f} before "
               "levelling, {:.4f} after", levelling.seam_vertices, levelling.seam_edges,
               levelling.step_before, levelling.step_after);
  return levelling;
}

}  // namespace

ViewImages TextureImages(const TextureOptions& o) {
  if (o.images == "original") return ViewImages::kOriginal;
  if (o.images == "corrected") return ViewImages::kCorrectedWhereThere;
  return o.water == "none" ? ViewImages::kCorrectedWhereThere : ViewImages::kOriginal;
}

std::vector<Rigid3d> RigPosesOf(const DenseInput& input) {
  std::map<ImageId, Rigid3d> rig_from_world;
  for (const auto& [id, frame] : input.model.frames) {
    rig_from_world[frame.left_image_id] = frame.rig_from_world;
    rig_from_world[frame.right_image_id] = frame.rig_from_world;
  }
  std::vector<Rigid3d> poses;
  for (const DenseView& v : input.views) {
    const auto found = rig_from_world.find(v.image_id);
    poses.push_back((found != rig_from_world.end() ? found->second : v.cam_from_world).Inverse());
  }
  return poses;
}

TextureResult TextureMesh(const TriangleMesh& mesh, const std::string& mesh_name,
                          const std::vector<DenseView>& views, const ViewImageLoader& load,
                          const TextureOptions& o, ProgressSink& progress,
                          const std::vector<Rigid3d>& world_from_rig) {
  TextureResult result;
  TextureSummary& s = result.summary;
  s.faces = mesh.faces.size();
  const FaceGeometry geometry = FaceGeometryOf(mesh);
  const FaceGraph graph = BuildFaceGraph(mesh);
  const FaceObservations observations =
      ObserveAndCheck(mesh, mesh_name, geometry, views, load, o, progress, s);
  const std::vector<ViewLights> lights = ViewLightsOf(o, views, world_from_rig);
  TexelColouring colouring;
  colouring.gamma = o.gamma;
  colouring.water = &result.water;
  colouring.lights = lights.empty() ? nullptr : &lights;
  if (o.water != "none") {
    FitTheWater(o, observations, geometry, views, lights, result);
    colouring.falloff = &result.falloff;
  }
  const Patches patches = SelectViewsAndGroup(mesh, graph, observations, views.size(), o, s);
  const Levelling levelling = LevelAndLog(mesh, geometry, graph, views, patches, load, colouring, o,
                                          progress, s);
  colouring.offsets = &levelling.offsets;
  AtlasOptions atlas;
  atlas.max_size = o.max_texture_size;
  atlas.padding = o.padding;
  result.atlas = BuildAtlas(mesh, geometry, views, patches, load, colouring, atlas, progress);
  s.atlases = result.atlas.textures.size();
  s.water = result.water.Describe();
  return result;
}

namespace {

// What a texture run consumes, from what was read: the model's files and images and the mesh.
std::string DigestOf(const DenseInput& model, const std::string& mesh_path) {
  Digest digest;
  digest.Update(DenseInputDigest(model)).UpdateFileStamp(mesh_path);
  return digest.Hex();
}

}  // namespace

const std::vector<std::string>& TextureOutputFiles() {
  static const std::vector<std::string> files{"texture/mesh.obj", "texture/mesh.mtl",
                                              "texture/mesh-colours.ply", "texture/report.json"};
  return files;
}

std::string TextureInputsDigest(const Project& project, const TextureOptions& o) {
  return DigestOf(ReadDenseInput(project, TextureImages(o)), MeshPathOf(project, o));
}

TextureSummary RunTexture(const TextureOptions& o, const ToolContext& tool) {
  Project project = Project::Open(tool.common.project);
  // Every input is read and checked before the run is recorded or anything written.
  const TextureInput input = ReadTextureInput(project, MeshPathOf(project, o), TextureImages(o));
  const std::string out_dir = (fs::path(project.Dir()) / "texture").string();
  CheckDirectoryCanBeWritten(out_dir);
  const std::string digest = DigestOf(input.model, input.mesh_path);
  TextureSummary summary;
  summary.out_dir = out_dir;
  const std::optional<StageRunRow> last = LastSuccessfulRun(project.Db(), "texture");
  if (!tool.common.force && last && IsUpToDate(*last, tool.run.options_json, digest) &&
      FirstMissingFile(project, TextureOutputFiles()).empty()) {
    spdlog::info("texture: {} is up to date (the same mesh, model, images and options as run "
                 "{}); --force redoes it", out_dir, IdText(last->run_id));
    summary.up_to_date = true;
    return summary;
  }
  RecordStageRun(project.Db(), tool.run, digest, [&](StageRunId) {
    const TextureResult result = TextureMesh(input.mesh, input.mesh_path, input.model.views,
                                             LoadViewImage, o, tool.progress,
                                             RigPosesOf(input.model));
    WriteTextureOutput(out_dir, input.mesh, result.atlas,
                       ReportJson(result, tool.run.options_json).dump(2) + "\n");
    summary = result.summary;
    summary.out_dir = out_dir;
    return fmt::format("{} of {} faces textured in {} patches on {} textures; water {}",
                       summary.textured_faces, summary.faces, summary.patches, summary.atlases,
                       summary.water);
  });
  return summary;
}

}  // namespace benthic
