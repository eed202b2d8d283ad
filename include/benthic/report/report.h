#pragma once
// benthic-report: the survey report of a project, <project>/report/index.html, one
// self-contained page (inline SVG plots, PNG images beside it in report/, no network, no
// script but the one that marks an image that did not load). docs/run.md describes it;
// benthic-run writes it at the end of every run (run/run.h, WriteProjectReport).
//
// The sections in order, each an HTML <section> with this id; a section whose input does not
// exist yet says "not available: <why>" instead:
//   survey        frames, images, cameras (model, size, focal length, distortion), the rig's
//                 baseline (database and sparse/rig.txt), the water where a benthic-synth
//                 survey's scene.yaml says it                         (survey_section.cc)
//   stages        each stage's latest run from stage_runs: time, outcome, message, options
//                 (collapsed), earlier runs; the last benthic-run's outcomes (logs/run.json)
//                                                                     (stages_section.cc)
//   trajectory    the registered cameras seen from above (inline SVG), unregistered frames
//                 marked between their registered neighbours          (plots.h)
//   coverage      the dense cloud (else the sparse points) seen from above, coloured by the
//                 number of views: report/coverage.png                (rasters.h)
//   reprojection  the histogram of the sparse points' reprojection errors (inline SVG)
//   thumbnails    the first, middle and last frames, original and colour-corrected:
//                 report/thumbs/*.png                                 (rasters.h)
//   products      the sparse, dense, mesh and texture figures (PLY headers)
//   mesh-view     the textured mesh (texture/mesh-colours.ply, else mesh/mesh.ply) from
//                 above, orthographic, shaded, ray cast: report/mesh-view.png (rasters.h)
//   ground-truth  benthic-eval's results in eval/: the table, the histogram, the heat map
//                 (copied to report/eval-heatmap.png)
// "From above" is along the registered cameras' mean viewing direction (top_view.h), so the
// trajectory, the coverage and the mesh view line up.
#include <string>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"

namespace benthic {

struct ReportOptions {
  int thumbnail_width = 192;       // pixels: the width of each thumbnail
  int map_size = 640;              // pixels: the longer side of the coverage map and mesh view
  int max_points = 300000;         // the coverage map draws at most this many points (evenly)

  void Register(OptionRegistry& registry);
};

// The sections' ids, in the page's order.
const std::vector<std::string>& ReportSectionIds();

// Writes <project>/report/index.html and its images (each atomically), reporting progress per
// section; returns the page's path. BadInput when `project` is not a project; a section whose
// input is missing or unreadable says so on the page instead.
std::string WriteReport(const std::string& project, const ReportOptions& options,
                        ProgressSink& progress);

}  // namespace benthic
