// benthic-report: a project's survey report, <project>/report/index.html (benthic-run starts
// it at the end of every run, and for `benthic-run report`).
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/report/report.h"

int main(int argc, char** argv) {
  benthic::ReportOptions options;
  const benthic::ToolInfo info{
      "benthic-report", "report",
      "Writes a project's survey report, <project>/report/index.html: one self-contained page "
      "(inline SVG, PNGs beside it in report/, nothing from the network) with the survey, the "
      "stages' runs, the camera trajectory, coverage, the reprojection errors, thumbnails, the "
      "dense and mesh figures, a view of the mesh and the errors against a ground truth; a "
      "section whose input does not exist yet says so. benthic-run runs it at the end of every "
      "run; `benthic-run report --project P` runs it on its own.\n"
      "  benthic-report --project P [--map-size 640] [--thumbnail-width 192]"};
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const std::string page = benthic::WriteReport(context.common.project, options, context.progress);
    spdlog::info("report: {}", page);
  });
}
