// benthic-synth: renders a synthetic underwater stereo survey with exact ground truth.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/synth/synth.h"

int main(int argc, char** argv) {
  benthic::SynthOptions options;
  benthic::ToolInfo info{
      "benthic-synth", "synth",
      "Renders a synthetic underwater stereo survey with exact ground truth: left/ and right/ "
      "images, calibration.yaml for benthic-init, and gt/ (true calibration, mesh, poses, depth, "
      "albedo).\n  benthic-synth --scene tank --rig highend --out tank-hi/ [--seed 7] "
      "[--frames 80] [--scale 0.25]"};
  info.uses_project = false;
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::SynthSummary s = benthic::GenerateSurvey(options, context);
    spdlog::info("wrote {} stereo pairs of {}x{} to {} in {:.1f} s ({:.2f} M rays/s)", s.frames,
                 s.width, s.height, options.out, s.seconds, s.rays_per_second / 1e6);
    spdlog::info("next: benthic-init --project P --left {0}/left --right {0}/right "
                 "--calibration {0}/calibration.yaml",
                 options.out);
  });
}
