// benthic-study (`benthic-run study`): the mono-vs-stereo study, every system on every survey.
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/study/study.h"

int main(int argc, char** argv) {
  benthic::StudyOptions options;
  benthic::ToolInfo info{
      "benthic-run study", "study",
      "Runs a study: every system (benthic's stereo and mono pipelines, COLMAP, OpenMVS) on "
      "every survey (benthic-synth's, or the user's own images with a ground-truth mesh), each "
      "row's final mesh evaluated against the ground truth with the same settings. Writes "
      "table.md and table.csv (mean and standard deviation of the distance to the ground "
      "truth, as the tank study reported them, then RMS, P95, F-scores and the fitted scale), "
      "figures/ (each row's error heatmap from one view on one colour scale, and every row's "
      "histogram on one plot), index.html and study.json into the study's folder. A peer that "
      "is not installed is a row marked 'not run' with the reason. A second run reuses every "
      "result whose inputs did not change. Exit 2 for a bad study file (nothing runs) or when a "
      "row failed on bad input (a stage's exit 2), 1 when a row failed otherwise.\n"
      "  benthic-run study configs/studies/tank.yaml [--scale 0.5] [--frames N] [--out DIR] "
      "[--force]"};
  info.uses_project = false;
  int code = 0;
  const int tool_code = benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::Study study = benthic::ReadStudy(options.file.front(), options);
    const std::vector<benthic::StudyRow> rows = benthic::RunStudy(study, context);
    std::size_t failed = 0;
    bool bad_input = false;
    for (const benthic::StudyRow& r : rows) {
      failed += r.outcome == "failed" ? 1 : 0;
      bad_input = bad_input || r.bad_input;
    }
    spdlog::info("study: {} of {} rows failed; the study is in {}", failed, rows.size(),
                 study.out);
    code = bad_input ? benthic::kExitBadInput : failed > 0 ? benthic::kExitFailure : 0;
  });
  return tool_code != 0 ? tool_code : code;
}
