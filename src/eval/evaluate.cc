// The benthic-eval stage: read, align, measure, write (the steps of eval.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "benthic/camera/calibration.h"
#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/eval/coarse_alignment.h"
#include "benthic/eval/crop.h"
#include "benthic/eval/eval.h"
#include "benthic/eval/report.h"
#include "benthic/eval/sampling.h"
#include "benthic/eval/visibility.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr std::size_t kIcpPoints = 50000;  // ICP uses an even subset of the model samples

// Logs (at debug level) how long each step took.
class Stopwatch {
 public:
  void Log(const std::string& step) {
    const auto now = std::chrono::steady_clock::now();
    spdlog::debug("eval: {} in {:.2f} s", step, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

struct Inputs {
  Model model, gt;
  std::vector<PosePair> poses;  // matched cameras; empty when either side has none
  std::string model_poses, gt_poses;  // where they came from ("" when absent)
  std::vector<SurveyCamera> survey_cameras;  // --gt-visible: the survey's true cameras
  std::string visible_poses, visible_rig;    // and the files they came from
};

// `given`, or the file `name` beside `neighbour` when it exists, or "".
std::string GivenOrBeside(const std::string& given, const std::string& neighbour,
                          const char* name) {
  if (!given.empty()) return given;
  const fs::path beside = fs::path(neighbour).parent_path() / name;
  return fs::exists(beside) ? beside.string() : "";
}

// --gt-visible's cameras, from the true poses and calibration beside the ground truth (or
// given), which must exist.
void ReadSurveyCameras(const EvalOptions& o, const std::string& poses, const std::string& rig,
                       Inputs& in) {
  const fs::path dir = fs::path(o.gt).parent_path();
  if (poses.empty()) {
    throw BadInput("--gt-visible needs the survey's true poses: --gt-poses is not given and " +
                   (dir / "poses.txt").string() + " does not exist");
  }
  if (rig.empty()) {
    throw BadInput("--gt-visible needs the survey's true calibration: --gt-rig is not given "
                   "and " + (dir / "true_calibration.yaml").string() + " does not exist");
  }
  if (fs::exists(dir / "port.yaml")) {
    throw BadInput((dir / "port.yaml").string() + ": the survey was rendered through a flat "
                   "port, whose refraction --gt-visible does not model; leave --gt-visible out");
  }
  in.survey_cameras =
      StereoSurveyCameras(ReadGroundTruthPoses(poses), ReadStereoCalibration({rig}, "m"));
  if (in.survey_cameras.empty()) {
    throw BadInput(poses + ": no frames, so no cameras for --gt-visible");
  }
  in.visible_poses = poses;
  in.visible_rig = rig;
}

Inputs ReadInputs(const EvalOptions& o) {
  Inputs in;
  in.gt = ReadModel(o.gt);
  CheckManifoldMesh(in.gt);
  in.model = ReadModel(o.model);
  const std::string model_poses = GivenOrBeside(o.model_poses, o.model, "images.txt");
  const std::string gt_poses = GivenOrBeside(o.gt_poses, o.gt, "poses.txt");
  const std::string gt_rig = GivenOrBeside(o.gt_rig, o.gt, "true_calibration.yaml");
  if (o.init == "poses" && (model_poses.empty() || gt_poses.empty())) {
    throw BadInput("--init poses needs the model's COLMAP images.txt (--model-poses) and the "
                   "ground truth's poses.txt (--gt-poses); " +
                   std::string(model_poses.empty() ? "--model-poses" : "--gt-poses") +
                   " is not given and not found beside the file");
  }
  in.model_poses = model_poses;
  in.gt_poses = gt_poses;
  if (o.gt_visible) ReadSurveyCameras(o, gt_poses, gt_rig, in);
  if (!model_poses.empty() && !gt_poses.empty()) {
    std::optional<Rigid3d> right_from_left;
    if (!gt_rig.empty()) right_from_left = ReadStereoCalibration({gt_rig}, "m").right_from_left;
    in.poses = MatchPoses(ReadColmapImages(model_poses), ReadGroundTruthPoses(gt_poses),
                          right_from_left);
  }
  return in;
}

Sim3d CoarseAlign(const EvalOptions& o, const Inputs& in, const SurfaceSamples& model_samples,
                  EvalResult& result) {
  if (o.init == "identity") return Sim3d();
  if (o.init == "poses") {
    try {
      return FitCameraCentres(in.poses, o.FreeScale());
    } catch (const BadInput& e) {
      throw BadInput(in.model_poses + " against " + in.gt_poses + ": " + e.what());
    }
  }
  if (o.init == "global") {
    GlobalRegistrationOptions g;
    g.seed = static_cast<std::uint64_t>(o.seed);
    result.global = RegisterGlobally(model_samples.points, SampleSurface(in.gt, 100000, o.seed + 2).points, g);
    return result.global->gt_from_model;
  }
  return ReadTransformFile(o.init);
}

std::vector<Eigen::Vector3d> EvenSubset(const std::vector<Eigen::Vector3d>& points,
                                        std::size_t count) {
  if (points.size() <= count) return points;
  std::vector<Eigen::Vector3d> subset;
  subset.reserve(count);
  for (std::size_t k = 0; k < count; ++k) subset.push_back(points[k * points.size() / count]);
  return subset;
}

Model Transformed(const Model& model, const Sim3d& gt_from_model) {
  Model moved = model;
  for (auto& v : moved.vertices) v = gt_from_model * v;
  const Eigen::Matrix3f rotation = gt_from_model.rotation.cast<float>();
  for (auto& n : moved.normals) n = rotation * n;
  return moved;
}

// The ground truth's colour at a closest point (barycentric in its triangle).
Eigen::Vector3f GtColourAt(const Model& gt, const SurfaceHit& hit) {
  const Eigen::Vector3i& f = gt.faces[hit.face];
  const Eigen::Vector3d a = gt.vertices[f[0]], b = gt.vertices[f[1]], c = gt.vertices[f[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  const double wb = (hit.point - a).cross(c - a).dot(n) / area;
  const double wc = (b - a).cross(hit.point - a).dot(n) / area;
  return static_cast<float>(1 - wb - wc) * gt.colours[f[0]] + static_cast<float>(wb) * gt.colours[f[1]] +
         static_cast<float>(wc) * gt.colours[f[2]];
}

// The angle between two colours as RGB vectors, degrees (NaN when either is black).
double ColourAngleDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const double na = a.cast<double>().norm(), nb = b.cast<double>().norm();
  if (!(na > 1e-9 && nb > 1e-9)) return std::numeric_limits<double>::quiet_NaN();
  const double c = std::clamp(a.cast<double>().dot(b.cast<double>()) / (na * nb), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

// The one gain k that brings the model's colours nearest the ground truth's (least squares,
// sum |g - k m|^2): k = sum m.g / sum m.m.
double ColourGain(const std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>>& colours) {
  double mg = 0, mm = 0;
  for (const auto& [model, gt] : colours) {
    mg += model.cast<double>().dot(gt.cast<double>());
    mm += model.cast<double>().squaredNorm();
  }
  return mm > 0 ? mg / mm : 1;
}

struct Measured {
  std::vector<double> vertex_errors;  // NaN where cropped out
  std::vector<double> model_to_gt, gt_to_model, photometric, photometric_angle;
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> colours;  // (model, gt) per sample
  std::vector<double> gt_to_model_seen;  // --gt-visible: gt_to_model of the samples seen
};

constexpr int kMinCameras = 2;  // --gt-visible keeps the gt samples this many cameras see

// --gt-visible: the gt -> model distances of the samples the survey's cameras saw.
std::vector<double> SeenDistances(const Inputs& in, const SurfaceSamples& gt_samples,
                                  const std::vector<double>& gt_to_model,
                                  const ToolContext& context) {
  const auto start = std::chrono::steady_clock::now();
  VisibilityOptions visibility;
  visibility.min_cameras = kMinCameras;
  const std::vector<bool> seen =
      SeenByCameras(in.gt, in.survey_cameras, gt_samples.points, visibility,
                    {&context.progress, "eval", "visibility of the gt samples"});
  std::vector<double> kept;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (seen[i]) kept.push_back(gt_to_model[i]);
  }
  if (kept.empty()) {
    throw BadInput("--gt-visible: none of the " + std::to_string(seen.size()) + " samples of " +
                   in.gt.path + " is seen by " + std::to_string(kMinCameras) + " of the " +
                   std::to_string(in.survey_cameras.size()) + " cameras of " + in.visible_poses +
                   " and " + in.visible_rig + "; are they that survey's?");
  }
  spdlog::info("eval: --gt-visible keeps {} of {} ground-truth samples ({:.1f} %), those seen "
               "by at least {} of the {} cameras", kept.size(), seen.size(),
               100.0 * static_cast<double>(kept.size()) / static_cast<double>(seen.size()),
               kMinCameras, in.survey_cameras.size());
  spdlog::debug("eval: the visibility of the ground-truth samples in {:.2f} s",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return kept;
}

Measured Measure(const EvalOptions& o, const Inputs& in, const TriangleSurface& gt_surface,
                 const Model& aligned, const SurfaceSamples& samples, const Sim3d& gt_from_model,
                 const ToolContext& context, EvalResult& result) {
  Measured m;
  std::vector<Eigen::Vector3d> moved(samples.points.size());
  for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = gt_from_model * samples.points[i];
  std::vector<bool> keep(moved.size(), true);
  if (o.crop == "gt-bbox") keep = CropToFootprint(moved, FootprintOf(in.gt));
  const std::vector<SurfaceHit> hits =
      gt_surface.Closest(moved, {&context.progress, "eval", "distances model -> gt"});
  m.vertex_errors.assign(samples.vertex_count, std::numeric_limits<double>::quiet_NaN());
  const bool colour = samples.colours.size() == moved.size() && in.gt.HasColour();
  std::size_t near = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!keep[i]) continue;
    if (i < samples.vertex_count) m.vertex_errors[i] = hits[i].distance;
    m.model_to_gt.push_back(hits[i].distance);
    near += hits[i].distance <= o.max_distance;
    if (colour && samples.colours[i].allFinite()) {
      const Eigen::Vector3f gt_colour = GtColourAt(in.gt, hits[i]);
      const Eigen::Vector3f model_colour =
          samples.colours[i].cwiseMax(0.0f).array().pow(static_cast<float>(o.model_gamma));
      m.photometric.push_back((gt_colour - model_colour).norm());
      m.colours.emplace_back(model_colour, gt_colour);
      const double angle = ColourAngleDeg(gt_colour, model_colour);
      if (std::isfinite(angle)) m.photometric_angle.push_back(angle);
    }
  }
  result.cropped_out = moved.size() - m.model_to_gt.size();
  if (m.model_to_gt.empty() || near < std::max<std::size_t>(1, m.model_to_gt.size() / 100)) {
    throw BadInput("no overlap after alignment: " + std::to_string(near) + " of " +
                   std::to_string(m.model_to_gt.size()) + " model samples (after --crop " +
                   o.crop + ") lie within --max-distance of " + o.gt + " (model " + o.model +
                   "); check --init and --scale");
  }
  const SurfaceSamples gt_samples = SampleSurface(in.gt, o.samples, o.seed + 1);
  const QueryProgress reverse{&context.progress, "eval", "distances gt -> model"};
  const std::vector<SurfaceHit> back =
      aligned.IsMesh() ? TriangleSurface(aligned).Closest(gt_samples.points, reverse)
                       : PointCloudIndex(aligned.vertices).Nearest(gt_samples.points, reverse);
  for (const auto& hit : back) m.gt_to_model.push_back(hit.distance);
  if (!in.survey_cameras.empty()) {
    m.gt_to_model_seen = SeenDistances(in, gt_samples, m.gt_to_model, context);
  }
  return m;
}

// --gt-visible's figures: completeness and F-scores over the seen part of the ground truth.
VisibleGtResult VisibleFigures(const EvalOptions& o, const Inputs& in, const Measured& m) {
  VisibleGtResult v;
  v.poses_path = in.visible_poses;
  v.rig_path = in.visible_rig;
  v.cameras = in.survey_cameras.size();
  v.min_cameras = kMinCameras;
  v.samples = m.gt_to_model.size();
  v.kept = m.gt_to_model_seen.size();
  v.gt_to_model = Summarise(m.gt_to_model_seen);
  for (double t : o.ThresholdsMetres()) {
    v.scores.push_back(ScoreAt(m.model_to_gt, m.gt_to_model_seen, t));
  }
  return v;
}

// The ground truth's x-y bounds, where --heatmap-view gt puts the heatmap.
std::optional<Eigen::AlignedBox2d> HeatmapFootprint(const EvalOptions& o, const Model& gt) {
  if (o.heatmap_view != "gt") return std::nullopt;
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector3d& v : gt.vertices) box.extend(v.head<2>());
  return box;
}

// Every report is made in memory first, then written; metrics.json, which marks --out as
// holding a run, comes last, so that a run that fails leaves no metrics.json to block a rerun
// (and no folder it made).
void WriteReports(const EvalOptions& o, const EvalResult& result, const Model& aligned,
                  const Model& gt, const Measured& m) {
  const fs::path out(o.out);
  const std::string metrics = MetricsJson(result);
  const std::vector<TableEntry> rows = {TableEntryOf(metrics, "this run")};
  const std::string histogram =
      HistogramSvg(m.model_to_gt, o.clip, o.bins, result.label + ": model to ground truth");
  const Raster heatmap = RenderHeatmap(aligned, m.vertex_errors, o.clip, o.heatmap_size,
                                       HeatmapFootprint(o, gt));
  const bool made = !fs::exists(out);
  fs::create_directories(out);
  try {
    WriteFileAtomic((out / "table.md").string(), TableMarkdown(rows));
    WriteFileAtomic((out / "table.csv").string(), TableCsv(rows));
    WriteErrorsPly((out / "errors.ply").string(), aligned, m.vertex_errors, o.clip);
    WriteFileAtomic((out / "histogram.svg").string(), histogram);
    WriteHeatmap((out / "heatmap.png").string(), heatmap);
    WriteFileAtomic((out / "metrics.json").string(), metrics);
  } catch (...) {
    std::error_code ec;
    if (made) fs::remove_all(out, ec);
    throw;
  }
}

EvalResult StartResult(const EvalOptions& o, const ToolContext& context, const Inputs& in) {
  EvalResult result;
  result.label = o.Label();
  result.model_path = o.model;
  result.gt_path = o.gt;
  result.options_json = context.run.options_json;
  result.init = o.init;
  result.scale_mode = o.scale;
  result.crop = o.crop;
  result.clip = o.clip;
  result.model_is_mesh = in.model.IsMesh();
  return result;
}

void CheckOutput(const EvalOptions& o, bool force) {
  if (!force && fs::exists(fs::path(o.out) / "metrics.json")) {
    throw BadInput("--out " + o.out + " already holds a benthic-eval run (metrics.json); pass "
                   "--force to replace it");
  }
  CheckDirectoryCanBeWritten(o.out);
}

}  // namespace

EvalSummary Evaluate(const EvalOptions& o, const ToolContext& context) {
  CheckOutput(o, context.common.force);
  Stopwatch clock;
  const Inputs in = ReadInputs(o);
  clock.Log("read the model and the ground truth");
  EvalResult result = StartResult(o, context, in);
  const SurfaceSamples samples = SampleSurface(in.model, o.samples, o.seed);
  clock.Log("sampled the model");
  result.coarse_gt_from_model = CoarseAlign(o, in, samples, result);
  result.gt_from_model = result.coarse_gt_from_model;
  clock.Log("coarse alignment (" + o.init + ")");
  const TriangleSurface gt_surface(in.gt);
  clock.Log("built the ground truth's AABB tree");
  if (o.icp) {
    IcpOptions icp;
    icp.free_scale = o.FreeScale();
    icp.max_distance = o.max_distance;
    icp.progress = &context.progress;
    try {
      result.icp = RefineAlignment(gt_surface, EvenSubset(samples.points, kIcpPoints),
                                   result.coarse_gt_from_model, icp);
    } catch (const BadInput& e) {
      throw BadInput(o.model + " against " + o.gt + ": " + e.what());
    }
    result.gt_from_model = result.icp->gt_from_model;
  }
  clock.Log("ICP");
  const Model aligned = Transformed(in.model, result.gt_from_model);
  const Measured m = Measure(o, in, gt_surface, aligned, samples, result.gt_from_model, context, result);
  clock.Log("distances both ways");
  result.model_samples = m.model_to_gt.size();
  result.gt_samples = m.gt_to_model.size();
  result.model_to_gt = Summarise(m.model_to_gt);
  result.gt_to_model = Summarise(m.gt_to_model);
  result.hausdorff = std::max(result.model_to_gt.max, result.gt_to_model.max);
  for (double t : o.ThresholdsMetres()) result.scores.push_back(ScoreAt(m.model_to_gt, m.gt_to_model, t));
  if (!in.survey_cameras.empty()) result.gt_visible = VisibleFigures(o, in, m);
  if (!m.photometric.empty()) {
    result.photometric = Summarise(m.photometric);
    result.photometric_gain = ColourGain(m.colours);
    std::vector<double> scaled;
    for (const auto& [model, gt] : m.colours) {
      scaled.push_back((gt - static_cast<float>(result.photometric_gain) * model).norm());
    }
    result.photometric_scaled = Summarise(scaled);
  }
  if (!m.photometric_angle.empty()) result.photometric_angle = Summarise(m.photometric_angle);
  if (!in.poses.empty()) {
    result.poses = ComparePoses(in.poses, result.gt_from_model);
    try {
      result.poses->similarity_scale = FitCameraCentres(in.poses, /*free_scale=*/true).scale;
    } catch (const BadInput&) {  // too few or coincident cameras: the figure stays 0
    }
  }
  result.histogram = HistogramPercent(m.model_to_gt, o.clip, o.bins);
  WriteReports(o, result, aligned, in.gt, m);
  clock.Log("wrote the reports");
  return {result.model_to_gt.mean, result.model_to_gt.std, result.hausdorff,
          result.gt_from_model.scale, result.model_samples, result.gt_samples};
}

}  // namespace benthic
