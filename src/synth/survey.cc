#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>

#include "benthic/camera/calibration.h"
#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/progress.h"
#include "benthic/core/version.h"
#include "benthic/image/image_io.h"
#include "benthic/model/poses_file.h"
#include "benthic/synth/renderer.h"
#include "benthic/synth/rig_preset.h"
#include "benthic/synth/scale_bars.h"
#include "benthic/synth/scene.h"
#include "benthic/synth/synth.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

// The output folder: refused when it exists without --force; checked for writability.
void CheckOutput(const fs::path& out, bool force) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw BadInput(out.string() + ": exists and is not a folder");
    if (!force) {
      throw BadInput(out.string() + ": already exists; pass --force to replace it");
    }
  }
  CheckDirectoryCanBeWritten(out.string());
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void Emit(YAML::Emitter& y, const std::string& key, const Rgb& v) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2]
    << YAML::EndSeq;
}

std::string SceneYaml(const SynthOptions& o, const RigPreset& preset, const SceneSpec& spec,
                      const Scene& scene, const RenderSettings& rs, int frames) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << "benthic-synth-scene";
  y << YAML::Key << "version" << YAML::Value << 1;
  y << YAML::Key << "benthic_version" << YAML::Value << kVersion;
  y << YAML::Key << "options" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "scene" << YAML::Value << o.scene << YAML::Key << "rig" << YAML::Value << o.rig;
  y << YAML::Key << "seed" << YAML::Value << o.seed << YAML::Key << "frames" << YAML::Value << frames;
  y << YAML::Key << "scale" << YAML::Value << o.scale << YAML::Key << "water" << YAML::Value
    << o.water;
  y << YAML::Key << "samples" << YAML::Value << o.samples << YAML::Key << "shadows"
    << YAML::Value << o.shadows << YAML::Key << "port" << YAML::Value << o.port;
  if (o.scale_bars > 0) {  // only then: a survey without bars keeps its bytes
    y << YAML::Key << "scale_bars" << YAML::Value << o.scale_bars << YAML::Key
      << "scale_bar_noise" << YAML::Value << o.scale_bar_noise;
  }
  y << YAML::EndMap;
  y << YAML::Key << "image" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "width" << YAML::Value << preset.truth.left.width;
  y << YAML::Key << "height" << YAML::Value << preset.truth.left.height;
  y << YAML::Key << "format" << YAML::Value << (rs.sensor.jpeg_quality ? "jpeg" : "png");
  y << YAML::Key << "jpeg_quality" << YAML::Value << rs.sensor.jpeg_quality << YAML::EndMap;
  y << YAML::Key << "sensor" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "full_well_e" << YAML::Value << rs.sensor.full_well_e;
  y << YAML::Key << "read_noise_e" << YAML::Value << rs.sensor.read_noise_e;
  y << YAML::Key << "gamma" << YAML::Value << rs.sensor.gamma;
  y << YAML::Key << "exposure" << YAML::Value << rs.exposure;
  y << YAML::Key << "vignetting" << YAML::Value << "cos^4" << YAML::EndMap;
  y << YAML::Key << "water" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << rs.water.name;
  Emit(y, "attenuation_per_m", rs.water.attenuation);
  Emit(y, "backscatter", rs.water.backscatter);
  Emit(y, "backscatter_coefficient_per_m", rs.water.backscatter_coefficient);
  y << YAML::EndMap;
  y << YAML::Key << "lights" << YAML::Value << YAML::BeginSeq;
  for (const Light& l : rs.lights) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "position_in_rig" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << l.position_in_rig.x() << l.position_in_rig.y() << l.position_in_rig.z() << YAML::EndSeq;
    y << YAML::Key << "intensity" << YAML::Value << l.intensity;
    y << YAML::Key << "beam_exponent" << YAML::Value << l.beam_exponent << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "scene" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "nominal_altitude_m" << YAML::Value << NominalAltitudeM(spec.name);
  y << YAML::Key << "albedo_texel_m" << YAML::Value << spec.texel_m;
  y << YAML::Key << "mesh_vertices" << YAML::Value << scene.mesh.vertices.size();
  y << YAML::Key << "mesh_triangles" << YAML::Value << scene.mesh.faces.size();
  y << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string PortYaml(const FlatPort& port) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << "benthic-synth-port";
  y << YAML::Key << "version" << YAML::Value << 1;
  y << YAML::Key << "type" << YAML::Value << "flat";
  y << YAML::Key << "distance_m" << YAML::Value << port.distance_m
    << YAML::Comment("camera centre to the window's inner face, along the optical axis");
  y << YAML::Key << "thickness_m" << YAML::Value << port.thickness_m;
  y << YAML::Key << "n_glass" << YAML::Value << port.n_glass;
  y << YAML::Key << "n_water" << YAML::Value << port.n_water;
  y << YAML::Key << "intrinsics" << YAML::Value
    << "gt/true_calibration.yaml holds the cameras' in-air intrinsics";
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

// A survey as GenerateSurvey's steps build it up.
struct Survey {
  RigPreset preset;              // 1. the true rig and the calibration handed to the pipeline
  std::optional<FlatPort> port;  //    the flat port's window (--port flat)
  SceneSpec spec;                // 2. the scene's description
  Scene scene;                   //    and the scene
  RenderSettings settings;       // 3. water, lights, sensor, sampling, exposure
  std::vector<SynthScaleBar> bars;         // --scale-bars: the bars on the scene
  ScaleBarObservations bar_observations;   //   and who sees their ends
};

std::string ImageExtension(const RenderSettings& rs) { return rs.sensor.jpeg_quality ? ".jpg" : ".png"; }

// --scale-bars: the bars placed, painted into the scene's albedo (which `renderer` references,
// so before any view is rendered) and observed.
void LayScaleBars(const SynthOptions& o, const Renderer& renderer, Survey* survey) {
  if (o.scale_bars == 0) return;
  const SurveyViews views{survey->preset.truth, survey->scene.rig_from_world,
                          ImageExtension(survey->settings)};
  survey->bars = PlaceScaleBars(survey->scene, renderer, views, o.scale_bars);
  PaintScaleBars(survey->bars, &survey->scene);
  survey->bar_observations = ObserveScaleBars(survey->bars, renderer, views, o.scale_bar_noise,
                                              survey->spec.seed);
  for (std::size_t k = 0; k < survey->bars.size(); ++k) {
    spdlog::info("synth: scale bar {}: {:.4f} m, its ends seen in {} and {} images",
                 survey->bars[k].id, survey->bars[k].length_m,
                 survey->bar_observations[k][0].size(), survey->bar_observations[k][1].size());
  }
}

// 1-2. Rig and scene.
void MakeRigAndScene(const SynthOptions& o, int frames, Survey* survey) {
  RigPreset& preset = survey->preset = MakeRigPreset(o.rig, o.scale);
  std::optional<FlatPort>& port = survey->port;
  if (o.port == "flat") {
    // Behind a flat window the in-air focal length is the in-water one over n_water; the
    // calibration handed to the pipeline stays the in-water pinhole a calibration in the water
    // would find, which the refraction only approximately fits.
    port = FlatPort{};
    for (Camera* camera : {&preset.truth.left, &preset.truth.right}) {
      camera->params[0] /= port->n_water;
      camera->params[1] /= port->n_water;
    }
  }
  const Camera& left = preset.calibration.left;  // the in-water view: footprints and texels
  SceneSpec& spec = survey->spec;
  spec.name = o.scene;
  spec.seed = static_cast<std::uint64_t>(o.seed);
  spec.frames = frames;
  spec.baseline_m = preset.truth.BaselineM();
  spec.footprint_tan_x = 1.15 * 0.5 * left.width / left.Fx();  // margin for the distortion
  spec.footprint_tan_y = 1.15 * 0.5 * left.height / left.Fy();
  const double altitude = NominalAltitudeM(o.scene);
  spec.texel_m = std::max(0.0005, altitude / left.Fx());  // about one pixel's footprint
  spdlog::info("synth: {} scene, {} rig, {} frames of {}x{}", o.scene, o.rig, frames, left.width,
               left.height);
  survey->scene = MakeScene(spec);
}

// 3. Renderer settings.
RenderSettings SettingsFor(const SynthOptions& o, const Survey& survey) {
  RenderSettings rs;
  rs.water = WaterPreset(o.water);
  for (const auto& position : survey.preset.light_positions) {
    rs.lights.push_back({position, {0, 0, 1}, 1.0, survey.preset.light_beam_exponent});
  }
  rs.sensor = survey.preset.sensor;
  rs.samples_per_axis = o.samples;
  rs.shadows = o.shadows;
  rs.seed = survey.spec.seed;
  rs.exposure = ExposureFor(rs, NominalAltitudeM(o.scene));
  rs.port = survey.port;
  return rs;
}

// One rendered view's files in `staging`: its image, and for a left view (side 0) the depth
// and albedo ground truth.
void WriteView(const fs::path& staging, const std::string& extension, int jpeg_quality, int frame,
               int side, const RenderedView& view) {
  const std::string name = SurveyFrameName(frame, extension);
  WriteImage8((staging / (side == 0 ? "left" : "right") / name).string(), view.rgb.data(),
              view.width, view.height, 3, jpeg_quality);
  if (side == 0) {
    WriteImageFloat((staging / "gt/depth" / SurveyFrameName(frame, ".tif")).string(),
                    view.depth.data(), view.width, view.height, 1);
    WriteImage8((staging / "gt/albedo" / SurveyFrameName(frame, ".png")).string(),
                view.albedo.data(), view.width, view.height, 3);
  }
}

// 4. Every view rendered and written into `staging`; returns the rays cast.
std::uint64_t RenderViews(const Survey& survey, const Renderer& renderer, int frames,
                          const fs::path& staging, const ToolContext& context) {
  const RigPreset& preset = survey.preset;
  const RenderSettings& rs = survey.settings;
  for (const char* dir : {"left", "right", "gt/depth", "gt/albedo"}) {
    fs::create_directories(staging / dir);
  }
  const std::string extension = ImageExtension(rs);
  std::uint64_t rays = 0;
  double wait_seconds = 0;
  const RayGrid left_rays(preset.truth.left), right_rays(preset.truth.right);
  Progress progress(context.progress, "synth", "render", static_cast<std::size_t>(frames) * 2);
  // Each view is written on its own thread while the next one renders; at most one is pending.
  std::future<void> writing;
  const auto finish_writing = [&] {
    if (!writing.valid()) return;
    const auto wait_start = std::chrono::steady_clock::now();
    writing.get();  // rethrows a failed write
    wait_seconds += Seconds(wait_start);
    progress.Advance();
  };
  for (int i = 0; i < frames; ++i) {
    const Rigid3d& rig_from_world = survey.scene.rig_from_world[i];
    for (int side = 0; side < 2; ++side) {
      const Camera& camera = side == 0 ? preset.truth.left : preset.truth.right;
      const Rigid3d cam_from_world =
          side == 0 ? rig_from_world : preset.truth.right_from_left * rig_from_world;
      RenderedView view = renderer.Render(camera, side == 0 ? left_rays : right_rays,
                                          cam_from_world, rig_from_world, rs,
                                          static_cast<std::uint64_t>(2 * i + side), side == 0);
      rays += view.rays;
      finish_writing();
      writing = std::async(std::launch::async, [&staging, &extension, &rs, i, side,
                                                view = std::move(view)] {
        WriteView(staging, extension, rs.sensor.jpeg_quality, i, side, view);
      });
    }
  }
  finish_writing();
  progress.Finish();
  spdlog::debug("synth: {:.2f} s of the rendering time went to waiting for images to be written",
                wait_seconds);
  return rays;
}

// The calibrations, the ground truth besides the views' and scene.yaml, into `staging`.
void WriteSurveyFiles(const SynthOptions& o, const Survey& survey, int frames,
                      const fs::path& staging) {
  WriteStereoCalibration(survey.preset.calibration, (staging / "calibration.yaml").string());
  WriteStereoCalibration(survey.preset.truth, (staging / "gt/true_calibration.yaml").string());
  WriteMeshPly((staging / "gt/mesh.ply").string(), survey.scene.mesh);
  WriteSynthPoses(survey.scene.rig_from_world, (staging / "gt/poses.txt").string());
  WriteFileAtomic((staging / "scene.yaml").string(),
                  SceneYaml(o, survey.preset, survey.spec, survey.scene, survey.settings, frames));
  if (survey.port) {
    WriteFileAtomic((staging / "gt/port.yaml").string(), PortYaml(*survey.port));
  }
  if (!survey.bars.empty()) {
    WriteFileAtomic((staging / "gt/scale_bars.yaml").string(),
                    ScaleBarsTruthYaml(survey.bars, survey.bar_observations));
    // The observations' error for benthic-sfm's check of the bars against each other: the
    // noise added, or a careful click's quarter pixel when they are exact.
    const double sigma_px = o.scale_bar_noise > 0 ? o.scale_bar_noise : 0.25;
    WriteFileAtomic((staging / "scale_bars.yaml").string(),
                    ScaleBarsUserYaml(survey.bars, survey.bar_observations, sigma_px));
  }
}

}  // namespace

SynthSummary GenerateSurvey(const SynthOptions& o, const ToolContext& context) {
  const auto start = std::chrono::steady_clock::now();
  fs::path out = fs::absolute(o.out).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "tank-hi/" names the folder tank-hi
  CheckOutput(out, context.common.force);
  const int frames = o.FrameCount();

  Survey survey;
  MakeRigAndScene(o, frames, &survey);  // 1-2
  const Scene& scene = survey.scene;
  spdlog::debug("synth: scene built in {:.2f} s ({} triangles, albedo {}x{})", Seconds(start),
                scene.mesh.faces.size(), scene.albedo.Nx(), scene.albedo.Ny());
  survey.settings = SettingsFor(o, survey);  // 3
  const Renderer renderer(scene.mesh, scene.albedo);
  spdlog::debug("synth: ray-casting structure built at {:.2f} s", Seconds(start));
  LayScaleBars(o, renderer, &survey);

  // 4. Write into a staging folder, put in place once complete.
  // A run that fails (a full disk) removes its staging folder; a killed one's goes at the next.
  const fs::path staging = StagingFolderFor(out.string());
  std::uint64_t rays = 0;
  try {
    rays = RenderViews(survey, renderer, frames, staging, context);
    spdlog::debug("synth: rendered at {:.2f} s", Seconds(start));
    WriteSurveyFiles(o, survey, frames, staging);
    PutFolderInPlace(staging.string(), out.string());
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }

  SynthSummary summary;
  summary.frames = frames;
  summary.width = survey.preset.calibration.left.width;
  summary.height = survey.preset.calibration.left.height;
  summary.seconds = Seconds(start);
  summary.rays_per_second = rays / std::max(1e-9, summary.seconds);
  return summary;
}

}  // namespace benthic
