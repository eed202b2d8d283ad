#pragma once
// benthic-eval: how far a reconstruction is from a ground-truth mesh (docs/eval.md).
//
// The steps, in order:
//   1. ReadModel, CheckManifoldMesh  the model (PLY mesh or cloud, OBJ, COLMAP points3D.txt)
//                                    and the ground truth, a manifold mesh        (model.h)
//   2. SampleSurface                 model vertices + seeded uniform area samples  (sampling.h)
//   3. coarse alignment              identity, a 4x4 file, camera centres (Umeyama) or FPFH +
//                                    RANSAC     (coarse_alignment.h, global_registration.h)
//   4. RefineAlignment               robust point-to-plane ICP, optional free scale (icp.h)
//   5. CropToFootprint               --crop gt-bbox                               (crop.h)
//   6. TriangleSurface, PointCloudIndex  exact closest points, model -> gt and gt -> model
//                                    (CGAL AABB tree / k-d tree)                  (surface.h)
//      SeenByCameras                 --gt-visible: the gt samples >= 2 of the survey's
//                                    cameras see (projection, Embree rays)        (visibility.h)
//   7. Summarise, ScoreAt            statistics, Hausdorff, accuracy / completeness / F-score,
//                                    photometric distance and angle (colours from the model's
//                                    vertices or its texture)                     (statistics.h)
//   8. ComparePoses                  camera-pose errors when both sides have poses (poses.h)
//   9. WriteReports                  metrics.json, table.md/csv, errors.ply, histogram.svg,
//                                    heatmap.png                                  (report.h)
// `benthic-eval table` assembles several runs' metrics.json into one table       (table.h)
#include <cstdint>
#include <string>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"

namespace benthic {

struct EvalOptions {
  std::string model;                // the reconstruction: .ply (mesh or cloud), .obj, points3D.txt
  std::string gt;                   // the ground-truth mesh (.ply or .obj), manifold
  std::string out;                  // the folder to write the reports into
  std::string scale = "fixed";      // fixed (stereo: metric) or free (mono: a similarity)
  std::string init = "identity";    // identity, poses, global, or a FILE.txt with a 4x4 matrix
  std::string crop = "gt-bbox";     // gt-bbox (inside the gt's x-y footprint) or none
  std::string label;                // the row's name in tables; default: the model's file name
  bool icp = true;                  // refine the coarse alignment with ICP
  int samples = 200000;             // uniform area samples per side, besides the vertices
  int seed = 1;                     // sampling and RANSAC seed
  double max_distance = 0.1;        // metres: ICP's correspondence limit and the overlap test
  std::string thresholds = "5,10,20";  // mm: accuracy / completeness / F-score thresholds
  double clip = 0.12;               // metres: the top of the error colour scale
  std::string model_poses;          // COLMAP images.txt; default: images.txt beside --model
  std::string gt_poses;             // benthic-synth poses.txt; default: poses.txt beside --gt
  std::string gt_rig;               // the true stereo calibration (right images' poses);
                                    // default: true_calibration.yaml beside --gt
  bool gt_visible = false;          // also score completeness over the gt surface seen by at
                                    // least 2 of the survey's cameras (needs --gt-poses, --gt-rig)
  int heatmap_size = 1024;          // pixels along the heatmap's longer side
  std::string heatmap_view = "gt";  // gt: the heatmap spans the ground truth's x-y footprint
                                    // (the same view for every run); model: the model's
  int bins = 60;                    // histogram bins between 0 and --clip
  double model_gamma = 1;           // the model's colours are value^model_gamma in the ground
                                    // truth's (linear) units: 2.2 for benthic-texture's output

  void Register(OptionRegistry& registry);
  void Check() const;
  std::vector<double> ThresholdsMetres() const;  // parsed --thresholds, in metres
  std::string Label() const;
  bool FreeScale() const { return scale == "free"; }
};

struct EvalSummary {
  double mean = 0;          // model -> gt, metres
  double std = 0;
  double hausdorff = 0;
  double scale = 1;         // the fitted scale of gt_from_model
  std::size_t model_samples = 0;
  std::size_t gt_samples = 0;
};

// Reads, aligns, measures and writes the reports into options.out (each file atomically, and
// only after every input has been checked). Throws BadInput naming the file for bad input.
EvalSummary Evaluate(const EvalOptions& options, const ToolContext& context);

struct TableOptions {
  std::vector<std::string> runs;  // benthic-eval output folders (or their metrics.json)
  std::string out;                // table.md; table.csv is written beside it

  void Register(OptionRegistry& registry);
  void Check() const;
};

// Writes the Markdown table and its CSV twin; returns the number of rows. An existing table (or
// CSV) is replaced only with `force`.
std::size_t AssembleTable(const TableOptions& options, bool force);

// benthic-eval as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo EvalToolInfo(const EvalOptions& options);

}  // namespace benthic
