// The benthic-mvs stage: the steps of mvs.h.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "benthic/core/atomic_file.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/stage_run.h"
#include "benthic/image/colmap_depth_map.h"
#include "benthic/image/image.h"
#include "benthic/mvs/mvs.h"
#include "dense_layout.h"
#include "dense_steps.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string ResolveEngine(const MvsOptions& o, const DenseInput& input) {
  bool pairs = false;
  for (const DenseView& v : input.views) pairs = pairs || v.partner >= 0;
  const std::string engine = o.engine == "auto" ? (pairs ? "stereo" : "patchmatch") : o.engine;
  if (engine == "stereo" && !pairs) {
    throw BadInput(input.sparse_dir + ": --engine stereo needs a stereo model (frames in rig.txt); "
                   "this model has none: use --engine patchmatch");
  }
  return engine;
}

// The views that get a depth map: stereo, each frame's left image; patchmatch, every image.
std::vector<int> ReferenceViews(const DenseInput& input, const std::string& engine) {
  std::vector<int> refs;
  for (std::size_t i = 0; i < input.views.size(); ++i) {
    const DenseView& v = input.views[i];
    if (engine != "stereo" || (v.left && v.partner >= 0)) refs.push_back(static_cast<int>(i));
  }
  return refs;
}

// --image-range FIRST:END as positions in the reference views; all of them when empty.
std::pair<int, int> ParseRange(const std::string& range, int count) {
  if (range.empty()) return {0, count};
  const std::size_t colon = range.find(':');
  std::size_t used_a = 0, used_b = 0;
  int a = -1, b = -1;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    a = std::stoi(range.substr(0, colon), &used_a);
    b = std::stoi(range.substr(colon + 1), &used_b);
  } catch (const std::exception&) {
    a = -1;
  }
  if (a < 0 || used_a != colon || used_b != range.size() - colon - 1 || b <= a || b > count) {
    throw BadInput("--image-range " + range + ": expected FIRST:END with 0 <= FIRST < END <= " +
                   std::to_string(count) + " (the model's reference views, 0-based, END excluded)");
  }
  return {a, b};
}

}  // namespace

std::string MvsInputsDigest(const Project& project) {
  return DenseInputDigest(ReadDenseInput(project));
}

MvsSummary RunMvs(const MvsOptions& o, const ToolContext& tool) {
  Project project = Project::Open(tool.common.project);
  // Every input is read and checked before the run is recorded or anything written.
  DenseSteps steps(project, o, tool);
  steps.input = ReadDenseInput(project);
  MvsSummary summary;
  summary.engine = ResolveEngine(o, steps.input);
  steps.engine = summary.engine;
  steps.references = ReferenceViews(steps.input, summary.engine);
  summary.views = static_cast<int>(steps.references.size());
  const auto [first, end] = ParseRange(o.image_range, summary.views);
  steps.fallback = SurveyDepthRange(steps.input, o.range_margin);
  summary.dense_dir = steps.layout.Dir();
  CheckDirectoryCanBeWritten(summary.dense_dir);
  const std::string digest = DenseInputDigest(steps.input);
  RecordStageRun(project.Db(), tool.run, digest, [&](StageRunId run) {
    steps.Begin(run, digest);
    steps.ComputeDepthMaps(first, end, summary);
    const bool filtered = steps.GeometricPass() && steps.FilterDepthMaps(summary);
    summary.fused = filtered && steps.Fuse(summary);
    std::string message = fmt::format("{} engine, {} depth maps ({} computed, {} reused)",
                                      summary.engine, summary.views, summary.computed,
                                      summary.reused);
    if (summary.fused) {
      message += fmt::format(", {} fused points", summary.fusion.points);
    } else {
      message += ", not fused yet: the maps of other image ranges are missing";
    }
    return message;
  });
  return summary;
}

}  // namespace benthic
