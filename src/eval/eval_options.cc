#include <filesystem>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/eval/eval.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {
constexpr double kMaxThresholdMm = 1e6;  // a kilometre
}  // namespace

void EvalOptions::Register(OptionRegistry& r) {
  r.Add("model", &model, "the reconstruction: a .ply mesh or point cloud, an .obj mesh, or a "
                         "COLMAP sparse model's points3D.txt");
  r.Add("gt", &gt, "the ground-truth mesh (.ply or .obj; manifold), e.g. a survey's gt/mesh.ply");
  r.Add("out", &out, "the folder to write metrics.json, table.md/.csv, errors.ply, "
                     "histogram.svg and heatmap.png into");
  r.AddChoice("scale", &scale, {"fixed", "free"},
              "fixed (stereo: the model is metric) or free (mono: also fit a scale)");
  r.Add("init", &init, "coarse alignment: identity, poses (fit the model's camera centres to "
                       "the ground truth's), global (FPFH + RANSAC) or a FILE.txt holding a "
                       "row-major 4x4 gt_from_model");
  r.AddChoice("crop", &crop, {"gt-bbox", "none"},
              "gt-bbox: measure only model samples over the ground truth's x-y bounding box; "
              "none: all");
  r.Add("label", &label, "the run's name in tables; default: the model's file name");
  r.Add("icp", &icp, "refine the coarse alignment with robust point-to-plane ICP");
  r.Add("samples", &samples, "uniform area samples on each side, besides the vertices")
      .AtLeast(0);
  r.Add("seed", &seed, "seed of the area sampling and of RANSAC").AtLeast(0);
  r.Add("max-distance", &max_distance,
        "metres: ICP's correspondence limit; fewer than 1% of samples this close is 'no "
        "overlap'")
      .Positive();
  r.Add("thresholds", &thresholds, "millimetres, comma-separated: the accuracy, completeness "
                                   "and F-score thresholds");
  r.Add("clip", &clip, "metres: the top of the error colour scale (errors.ply, heatmap.png)")
      .Positive();
  r.Add("model-poses", &model_poses, "COLMAP images.txt of the model's cameras; default: "
                                     "images.txt beside --model");
  r.Add("gt-poses", &gt_poses, "benthic-synth poses.txt; default: poses.txt beside --gt");
  r.Add("gt-rig", &gt_rig, "the true stereo calibration, for the right images' poses; default: "
                           "true_calibration.yaml beside --gt");
  r.Add("gt-visible", &gt_visible,
        "also report completeness and F-scores over the ground-truth surface seen by at least 2 "
        "of the survey's cameras (left and right of every frame, from --gt-poses and --gt-rig, "
        "by ray casting), besides the whole mesh's; off by default because it needs the "
        "survey's true poses and calibration, which a ground-truth mesh alone does not have");
  r.Add("heatmap-size", &heatmap_size, "pixels along the heatmap's longer side").Range(64, 8192);
  r.AddChoice("heatmap-view", &heatmap_view, {"gt", "model"},
              "gt: the heatmap spans the ground truth's x-y footprint, so that the heatmaps of every "
        "run on one ground truth show the same view at the same scale; model: the aligned "
        "model's footprint");
  r.Add("bins", &bins, "histogram bars between 0 and --clip (one more for larger errors)")
      .Range(1, 1000);
  r.Add("model-gamma", &model_gamma,
        "the model's colours (vertex colours or texture) are compared as value^model-gamma, in "
        "the ground truth's linear units: 1 for linear colours, 2.2 for benthic-texture's output "
        "(encoded like the images)")
      .Range(0.1, 5);
}

std::vector<double> EvalOptions::ThresholdsMetres() const {
  std::vector<double> values;
  std::stringstream list(thresholds);
  std::string item;
  while (std::getline(list, item, ',')) {
    double mm = 0;
    try {
      std::size_t used = 0;
      mm = std::stod(item, &used);
      if (item.find_first_not_of(" ", used) != std::string::npos) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw BadInput("--thresholds '" + thresholds + "': '" + item + "' is not a number of mm");
    }
    // 1e308 mm once named a column F@-9223372036854775808mm.
    if (!(mm > 0) || !(mm <= kMaxThresholdMm)) {
      throw BadInput("--thresholds '" + thresholds + "': each must be above 0 and at most " +
                     std::to_string(static_cast<int>(kMaxThresholdMm)) + " mm");
    }
    values.push_back(mm / 1000);
  }
  if (values.empty()) throw BadInput("--thresholds is empty; give e.g. 5,10,20 (mm)");
  return values;
}

std::string EvalOptions::Label() const {
  return label.empty() ? fs::path(model).filename().string() : label;
}

void EvalOptions::Check() const {
  if (model.empty()) throw BadInput("--model is required: the reconstruction to evaluate");
  if (gt.empty()) throw BadInput("--gt is required: the ground-truth mesh");
  if (out.empty()) throw BadInput("--out is required: the folder to write the reports into");
  const bool named = init == "identity" || init == "poses" || init == "global";
  if (!named && fs::path(init).extension() != ".txt") {
    throw BadInput("--init '" + init + "': must be identity, poses, global or a FILE.txt with a "
                   "4x4 matrix");
  }
  ThresholdsMetres();
}

}  // namespace benthic
