// benthic-run: a dive's whole pipeline, each stage as its own process.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/run/run.h"

namespace {

std::string StageList() {
  std::string list;
  for (const std::string& s : benthic::PipelineStageNames()) list += (list.empty() ? "" : ", ") + s;
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  benthic::RunOptions options;
  const benthic::ToolInfo info{
      "benthic-run", "run",
      "Runs a dive's whole pipeline, each stage as its own executable found beside benthic-run: " +
          StageList() +
          " (eval only with --gt). Every stage gets --config (a pipeline preset of "
          "configs/pipelines/, e.g. stereo.yaml, mono.yaml, fast.yaml: one section of options per "
          "stage). A stage whose last run had the same options and inputs is skipped; a changed "
          "option reruns that stage and the ones after it; a killed run, rerun, resumes. Logs go to "
          "<project>/logs/.\n"
          "  benthic-run --project P --left L --right R --calibration C [--config FILE] "
          "[--gt MESH] [--from STAGE] [--until STAGE]"};
  int code = 0;
  const int tool_code = benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::RunSummary s = benthic::RunPipeline(options, context);
    for (const benthic::StageOutcome& o : s.stages) {
      spdlog::info("run: {:<9} {:<9} {:>8.1f} s  {}", o.stage, o.outcome, o.seconds, o.reason);
    }
    code = s.exit_code;
  });
  return tool_code != 0 ? tool_code : code;
}
