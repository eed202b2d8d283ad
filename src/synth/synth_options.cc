#include <algorithm>
#include <cmath>

#include "benthic/core/error.h"
#include "benthic/synth/rig_preset.h"
#include "benthic/synth/synth.h"

namespace benthic {

void SynthOptions::Register(OptionRegistry& r) {
  r.AddChoice("scene", &scene, {"tank", "transect", "plane"},
              "tank (the study's rocks on a board), transect (a rugose seafloor, lawnmower "
              "path) or plane (a flat textured board)");
  r.AddChoice("rig", &rig, {"highend", "lowcost"}, "the stereo rig (configs/synth/rigs.md)");
  r.Add("out", &out, "the folder to write the survey into (must not exist unless --force)");
  r.Add("seed", &seed, "random seed: the same seed gives byte-identical output").AtLeast(0);
  r.Add("frames", &frames, "stereo pairs to render; 0 takes 80 x --scale up to 80 (at least 2)")
      .AtLeast(0);
  r.Add("scale", &scale,
        "image size factor: below 1 for quick runs (0.25: 340x256 highend), above 1 for large "
        "images (2: 2720x2048 highend)")
      .Above(0)
      .AtMost(kMaxSynthScale);
  r.AddChoice("water", &water, {"pure", "coastal", "turbid"}, "water type (attenuation, backscatter)");
  r.Add("samples", &samples, "samples per pixel along each axis (2: 4 per pixel)").Range(1, 8);
  r.Add("shadows", &shadows, "cast shadows from the rig's lights");
  r.AddChoice("port", &port, {"none", "flat"},
              "none, or flat: the cameras look through flat windows that bend the rays (Snell's "
              "law); calibration.yaml is then the usual pinhole approximation, gt/port.yaml the "
              "truth");
  r.Add("scale-bars", &scale_bars,
        "scale bars to lay on the scene where the survey sees them, each a dark strip with a "
        "target at both ends (tank 0.6 m, plane 0.5 m, transect 1 m long); their truth goes to "
        "gt/scale_bars.yaml, their ends' image observations to scale_bars.yaml (the file "
        "benthic-sfm --scale-bars reads); 0: none")
      .Range(0, 8);
  r.Add("scale-bar-noise", &scale_bar_noise,
        "standard deviation (pixels) of Gaussian noise on the scale bars' observations, like a "
        "user's clicks; 0: the exact projections")
      .AtLeast(0);
}

void SynthOptions::Check() const {
  if (out.empty()) throw BadInput("--out is required: the folder to write the survey into");
  if (scale_bars > 0 && port != "none") {
    throw BadInput("--scale-bars with --port " + port + ": the scale bars' observations are "
                   "projected without the port's refraction; use --port none");
  }
}

int SynthOptions::FrameCount() const {
  return frames > 0 ? frames : std::max(2, static_cast<int>(std::lround(80 * std::min(scale, 1.0))));
}

}  // namespace benthic
