#pragma once
// benthic-synth: a synthetic underwater stereo survey with exact ground truth.
//
// The steps, in order:
//   1. MakeRigPreset   the true rig and the calibration handed to the pipeline (rig_preset.h)
//   2. MakeScene       the ground-truth surface, its albedo and the survey path (scene.h)
//   3. Renderer        Embree ray casting of every left and right view with lights, water,
//                      vignetting, noise and camera response (renderer.h)
//   (with --scale-bars: PlaceScaleBars, PaintScaleBars, ObserveScaleBars between 2 and 3:
//                      bars on the surface, painted into the albedo, and who sees their ends;
//                      synth/scale_bars.h)
//   4. WriteSurvey     images, calibration, ground truth and scene.yaml into a staging folder,
//                      renamed to --out when complete (docs/synth-format.md)
#include <cstdint>
#include <string>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"

namespace benthic {

struct SynthOptions {
  std::string scene = "tank";   // tank, transect, plane
  std::string rig = "highend";  // highend, lowcost
  std::string out;              // the folder to write (must not exist unless --force)
  int seed = 7;                 // the same seed gives byte-identical output
  int frames = 0;               // stereo pairs; 0: 80 x scale (at least 2)
  double scale = 1.0;           // image size factor in (0, kMaxSynthScale], synth/rig_preset.h
  std::string water = "pure";   // pure, coastal, turbid
  int samples = 2;              // samples per pixel along each axis (2: 4 per pixel)
  bool shadows = true;          // cast shadows from the rig's lights
  std::string port = "none";    // none, or flat: a flat-port housing bends the rays (gt/port.yaml)
  int scale_bars = 0;           // scale bars laid on the scene (synth/scale_bars.h); 0: none
  double scale_bar_noise = 0;   // standard deviation (pixels) of the noise on their observations

  void Register(OptionRegistry& registry);
  void Check() const;
  int FrameCount() const;
};

struct SynthSummary {
  int frames = 0;
  int width = 0;
  int height = 0;
  double seconds = 0;
  double rays_per_second = 0;  // primary and shadow rays
};

SynthSummary GenerateSurvey(const SynthOptions& options, const ToolContext& context);

}  // namespace benthic
