// benthic-run: a dive's whole pipeline, each stage as its own process.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/project_lock.h"
#include "benthic/core/tool.h"
#include "benthic/run/process.h"
#include "benthic/run/run.h"

namespace {

std::string StageList() {
  std::string list;
  for (const std::string& s : benthic::PipelineStageNames()) list += (list.empty() ? "" : ", ") + s;
  return list;
}

int RunBatchCommand(int argc, char** argv) {
  benthic::BatchOptions options;
  benthic::ToolInfo info{
      "benthic-run batch", "run",
      "Runs the pipeline on every dive of a batch file in turn, going on past a dive that "
      "fails, and ends with a summary table (dive, outcome, frames registered, points, faces, "
      "time per stage). Exit 1 when a dive failed, 2 for a bad batch file.\n"
      "  benthic-run batch dives.yaml [--config FILE] [--force]"};
  info.uses_project = false;
  int code = 0;
  const int tool_code = benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::Batch batch = benthic::ReadBatch(options.file.front());
    const std::vector<benthic::DiveResult> results = benthic::RunBatch(batch, options, context);
    std::printf("%s", benthic::BatchTable(results).c_str());
    std::size_t failed = 0;
    for (const benthic::DiveResult& r : results) failed += r.ok ? 0 : 1;
    spdlog::info("batch: {} of {} dives worked", results.size() - failed, results.size());
    code = failed > 0 ? benthic::kExitFailure : 0;
  });
  return tool_code != 0 ? tool_code : code;
}

// benthic-run report: the project's report written again (benthic-report beside benthic-run).
struct NoOptions {
  void Register(benthic::OptionRegistry&) {}
};

int RunReportCommand(int argc, char** argv) {
  NoOptions options;
  benthic::ToolInfo info{
      "benthic-run report", "run",
      "Writes <project>/report/index.html, the survey report (one self-contained page: the "
      "survey, the stages' runs, the trajectory, coverage, reprojection errors, thumbnails, the "
      "dense and mesh figures, a view of the mesh, the ground-truth errors), from what the "
      "project holds now; a section whose input does not exist yet says so. Every benthic-run "
      "writes it at its end too.\n"
      "  benthic-run report --project P"};
  info.lock_file = benthic::kRunLockFileName;  // benthic-report takes the project's lock
  int code = 0;
  const int tool_code = benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::StageOutcome o = benthic::WriteProjectReport(context, /*force=*/true);
    code = o.outcome == "success" ? 0 : o.outcome == "bad-input" ? benthic::kExitBadInput
                                                                 : benthic::kExitFailure;
  });
  return tool_code != 0 ? tool_code : code;
}

// benthic-run study: benthic-study beside benthic-run, in this process's place (it links the
// evaluation and the report, which benthic-run itself does not need to start).
int RunStudyCommand(int argc, char** argv) {
  const std::string study = benthic::ExecutableDir() + "/benthic-study";
  std::vector<char*> args = {const_cast<char*>(study.c_str())};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(study.c_str(), args.data());
  std::fprintf(stderr, "benthic-run: error: %s cannot be started (%s); build it beside "
               "benthic-run\n", study.c_str(), std::strerror(errno));
  return benthic::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "batch") == 0) return RunBatchCommand(argc - 1, argv + 1);
  if (argc > 1 && std::strcmp(argv[1], "study") == 0) return RunStudyCommand(argc - 1, argv + 1);
  if (argc > 1 && std::strcmp(argv[1], "report") == 0) return RunReportCommand(argc - 1, argv + 1);
  benthic::RunOptions options;
  benthic::ToolInfo info{
      "benthic-run", "run",
      "Runs a dive's whole pipeline, each stage as its own executable found beside benthic-run: " +
          StageList() +
          " (eval only with --gt). Every stage gets --config (a pipeline preset of "
          "configs/pipelines/, e.g. stereo.yaml, mono.yaml, fast.yaml: one section of options per "
          "stage). A stage whose last run had the same options and inputs is skipped; a changed "
          "option reruns that stage and the ones after it; a killed run, rerun, resumes. Logs go to "
          "<project>/logs/, the survey report (after the stages, whether they worked or not) to "
          "<project>/report/index.html.\n"
          "  benthic-run --project P --left L --right R --calibration C [--config FILE] "
          "[--gt MESH] [--from STAGE] [--until STAGE]\n"
          "  benthic-run batch dives.yaml [--config FILE]\n"
          "  benthic-run study configs/studies/tank.yaml [--scale 0.5] [--out DIR]\n"
          "  benthic-run report --project P"};
  info.lock_file = benthic::kRunLockFileName;  // its stages take the project's lock
  info.creates_project = true;  // a new project's folder is locked too (init makes the rest)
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
