// benthic-eval: aligns a reconstruction to a ground-truth mesh and measures its error; the
// `table` subcommand assembles several runs into one table.
#include <cstring>

#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/eval/eval.h"

namespace {

int RunTable(int argc, char** argv) {
  benthic::TableOptions options;
  benthic::ToolInfo info{
      "benthic-eval table", "eval-table",
      "Assembles the metrics.json of several benthic-eval runs into one table (Markdown, and "
      "CSV beside it), one row per run under its --label.\n"
      "  benthic-eval table eval-a/ eval-b/ ... --out table.md"};
  info.uses_project = false;
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const std::size_t rows = benthic::AssembleTable(options, context.common.force);
    spdlog::info("wrote {} rows to {}", rows, options.out);
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "table") == 0) return RunTable(argc - 1, argv + 1);
  benthic::EvalOptions options;
  const benthic::ToolInfo info = benthic::EvalToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::EvalSummary s = benthic::Evaluate(options, context);
    spdlog::info("{}: mean {:.6f} m, std {:.6f} m, Hausdorff {:.6f} m, scale {:.6f} "
                 "({} model and {} gt samples); reports in {}",
                 options.Label(), s.mean, s.std, s.hausdorff, s.scale, s.model_samples,
                 s.gt_samples, options.out);
  });
}
