// benthic-eval as a tool: its --help summary (it works outside projects: no run record).
#include "benthic/eval/eval.h"

namespace benthic {

ToolInfo EvalToolInfo(const EvalOptions&) {
  ToolInfo info{
      "benthic-eval", "eval",
      "Aligns a reconstruction to a ground-truth mesh (coarse: identity, a 4x4 file, camera "
      "poses or FPFH + RANSAC; fine: robust point-to-plane ICP, optionally with scale) and "
      "measures point-to-surface distances both ways: metrics.json, table.md/.csv, errors.ply, "
      "histogram.svg, heatmap.png in --out.\n"
      "  benthic-eval --model mesh/poisson.ply --gt gt/mesh.ply --out eval/ [--scale free] "
      "[--init identity|poses|global|FILE.txt] [--crop gt-bbox|none] [--label \"...\"]\n"
      "  benthic-eval table eval-a/ eval-b/ ... --out table.md"};
  info.uses_project = false;
  return info;
}

}  // namespace benthic
