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
}

void SynthOptions::Check() const {
  if (out.empty()) throw BadInput("--out is required: the folder to write the survey into");
}

int SynthOptions::FrameCount() const {
  return frames > 0 ? frames : std::max(2, static_cast<int>(std::lround(80 * std::min(scale, 1.0))));
}

}  // namespace benthic
