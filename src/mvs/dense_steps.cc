#include "dense_steps.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/stage_run.h"
#include "benthic/image/colmap_depth_map.h"
#include "benthic/image/image.h"
#include "lru_cache.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr const char* kPhotometric = "depth-photometric";  // PatchMatch's first pass
constexpr const char* kRaw = "depth-raw";  // the engine's map: stereo, or PatchMatch's geometric
constexpr const char* kFiltered = "depth";
// Options that choose which maps a run computes, not how: a map of another range is reused.
const std::vector<std::string> kSelectionOptions = {"image-range"};

// `path`, with its folder made.
const std::string& Prepared(const std::string& path) {
  fs::create_directories(fs::path(path).parent_path());
  return path;
}

// A map of a view without any depth.
DepthMap NoDepth(const DenseView& v) {
  DepthMap map;
  map.width = v.camera.width;
  map.height = v.camera.height;
  map.depth.assign(static_cast<std::size_t>(map.width) * map.height, std::nanf(""));
  map.image_id = v.image_id;
  map.image_name = v.name;
  return map;
}

std::shared_ptr<const DepthMap> LoadMap(const std::string& path) {
  return std::make_shared<const DepthMap>(ReadDepthMap(path));
}

}  // namespace

DenseSteps::DenseSteps(Project& project, const MvsOptions& options, const ToolContext& tool)
    : layout(project.Dir()), project_(project), o_(options), tool_(tool) {}

void DenseSteps::Begin(StageRunId run, const std::string& inputs_digest) {
  run_ = run;
  digest_ = inputs_digest;
  Refresh();
  for (std::size_t r = 0; r < references.size(); ++r) position_[references[r]] = r;
  neighbours_.assign(references.size(), {});
  std::vector<std::vector<int>>& sources = sources_;
  sources.assign(references.size(), {});
  for (std::size_t r = 0; r < references.size(); ++r) {
    // Enough candidates that `neighbours` of them are references (a stereo partner is not).
    sources[r] = SelectNeighbours(input, references[r], 2 * o_.neighbours + 1, o_.min_angle_deg);
    for (const int v : sources[r]) {
      if (position_.count(v) > 0 && static_cast<int>(neighbours_[r].size()) < o_.neighbours) {
        neighbours_[r].push_back(v);
      }
    }
    if (sources[r].size() > static_cast<std::size_t>(o_.neighbours)) sources[r].resize(o_.neighbours);
  }
  WriteDenseModel(layout, input, references, sources);
}

void DenseSteps::Refresh() {
  runs_.clear();
  variants_.clear();
  for (StageRunRow& row : project_.Db().ReadStageRuns()) runs_[row.run_id] = std::move(row);
  for (const char* variant : {kPhotometric, kRaw, kFiltered}) {
    for (const ImageVariantRow& row : project_.Db().ReadImageVariants(variant)) {
      variants_[variant][row.image_id] = row;
    }
  }
}

bool DenseSteps::Done(const char* variant, int view) const {
  const DenseView& v = input.views[view];
  const auto rows = variants_.find(variant);
  if (rows == variants_.end()) return false;
  const auto row = rows->second.find(v.image_id);
  if (row == rows->second.end()) return false;
  if (!fs::is_regular_file(fs::path(project_.Dir()) / row->second.path)) return false;
  if (row->second.run_id == run_) return true;
  // --force redoes this run's own range of first-pass maps, and every later step; the maps of
  // other ranges stay theirs (a forced shard does not undo the others).
  const bool first_pass = std::string(variant) == (engine == "stereo" ? kRaw : kPhotometric);
  if (tool_.common.force && (!first_pass || in_range_.count(view) > 0)) return false;
  const auto earlier = runs_.find(row->second.run_id);
  return earlier != runs_.end() &&
         SameWork(earlier->second, tool_.run.options_json, digest_, kSelectionOptions);
}

void DenseSteps::Record(const char* variant, int view, const std::string& path) {
  const ImageVariantRow row{input.views[view].image_id, variant, layout.Relative(path), run_};
  project_.Db().SetImageVariant(row);
  variants_[variant][row.image_id] = row;
}

std::shared_ptr<const MvsView> DenseSteps::LoadView(int view) {
  const DenseView& v = input.views[view];
  return ViewFrom(v, UndistortImage(ReadViewImage(v), v.source_camera, v.camera));
}

std::shared_ptr<const MvsView> DenseSteps::ViewFrom(const DenseView& v,
                                                    const RgbImage& undistorted) {
  auto loaded = std::make_shared<MvsView>();
  loaded->camera = v.camera;
  loaded->cam_from_world = v.cam_from_world;
  loaded->width = v.camera.width;
  loaded->height = v.camera.height;
  loaded->grey = GreyOf(undistorted);
  for (float& g : loaded->grey) g = std::clamp(g, 0.0f, 1.0f);
  loaded->image_id = v.image_id;
  loaded->name = v.name;
  return loaded;
}

DepthRange DenseSteps::RangeOf(int view) const {
  const DepthRange range = ViewDepthRange(input.views[view], o_.range_margin, fallback);
  if (!range.from_points) {
    spdlog::warn("mvs: {} sees too few sparse points; searching the survey's depths {:.3f} to "
                 "{:.3f} m", input.views[view].name, range.min, range.max);
  }
  return range;
}

// PatchMatch's problem for the reference at position r, holding its views.
struct DenseSteps::Problem {
  std::vector<std::shared_ptr<const MvsView>> held;
  PatchMatchProblem problem;
};

DenseSteps::Problem DenseSteps::ProblemOf(std::size_t r, LruCache<MvsView>& views,
                                          std::shared_ptr<const MvsView> reference) {
  Problem p;
  const int view = references[r];
  p.held.push_back(reference ? std::move(reference) : views.Get(view));
  for (const int s : sources_[r]) p.held.push_back(views.Get(s));
  p.problem.reference = p.held[0].get();
  for (std::size_t k = 1; k < p.held.size(); ++k) p.problem.sources.push_back(p.held[k].get());
  p.problem.seeds = input.views[view].points;
  const DepthRange range = RangeOf(view);
  p.problem.depth_min = static_cast<float>(range.min);
  p.problem.depth_max = static_cast<float>(range.max);
  return p;
}

DepthMap DenseSteps::ComputeOne(int view) {
  const DenseView& ref = input.views[view];
  const RgbImage image = ReadViewImage(ref);
  WriteRgb8(Prepared(layout.Image(ref.name)), UndistortImage(image, ref.source_camera, ref.camera));
  const DepthRange range = RangeOf(view);
  const DenseView& partner = input.views[ref.partner];
  const RgbImage right = ReadViewImage(partner);
  WriteRgb8(Prepared(layout.Image(partner.name)), UndistortImage(right, partner.source_camera, partner.camera));
  return StereoDepthMap({&ref, &partner, &image, &right, range}, o_.stereo);
}

void DenseSteps::ComputeDepthMaps(int first, int end, MvsSummary& summary) {
  for (int r = first; r < end; ++r) in_range_.insert(references[r]);
  const bool stereo = engine == "stereo";
  const char* variant = stereo ? kRaw : kPhotometric;
  LruCache<MvsView> views([&](int v) { return LoadView(v); },
                          static_cast<std::size_t>(2 * o_.neighbours + 2));
  Progress progress(tool_.progress, "mvs", stereo ? "depth maps" : "depth maps (photometric)",
                    static_cast<std::size_t>(end - first));
  for (int r = first; r < end; ++r) {
    const int view = references[r];
    if (Done(variant, view)) {
      ++summary.reused;
    } else {
      const DenseView& v = input.views[view];
      const std::string path = stereo ? layout.RawDepth(v.name) : layout.PhotometricDepth(v.name);
      DepthMap map;
      if (stereo) {
        map = ComputeOne(view);
      } else {
        // The reference is undistorted once: for the workspace and for the problem.
        const RgbImage undistorted = UndistortImage(ReadViewImage(v), v.source_camera, v.camera);
        WriteRgb8(Prepared(layout.Image(v.name)), undistorted);
        if (sources_[r].empty()) {
          spdlog::warn("mvs: {} shares no sparse point with another image: it gets no depth map",
                       v.name);
          map = NoDepth(v);
        } else {
          const Problem p = ProblemOf(static_cast<std::size_t>(r), views, ViewFrom(v, undistorted));
          map = EstimatePatchMatch(p.problem, o_.patchmatch);
        }
      }
      WriteDepthMap(Prepared(path), map);
      Record(variant, view, path);
      ++summary.computed;
    }
    progress.Advance();
  }
  if (summary.reused > 0) {
    spdlog::info("mvs: {} depth map(s) of an earlier run with the same options and inputs reused "
                 "(--force redoes them)", summary.reused);
  }
}

bool DenseSteps::GeometricPass() {
  if (engine == "stereo") return true;
  Refresh();  // maps that other runs (other --image-range) recorded meanwhile
  LruCache<MvsView> views([&](int v) { return LoadView(v); },
                          static_cast<std::size_t>(2 * o_.neighbours + 2));
  LruCache<DepthMap> maps([&](int v) { return LoadMap(layout.PhotometricDepth(input.views[v].name)); },
                          static_cast<std::size_t>(2 * o_.neighbours + 2));
  Progress progress(tool_.progress, "mvs", "depth maps (geometric)", references.size());
  bool all = true;
  for (std::size_t r = 0; r < references.size(); ++r) {
    const int view = references[r];
    bool ready = Done(kPhotometric, view);
    for (const int s : sources_[r]) ready = ready && Done(kPhotometric, s);
    all = all && ready;
    if (!ready || Done(kRaw, view)) {
      progress.Advance();
      continue;
    }
    const DepthMap photometric = *maps.Get(view);
    DepthMap map = photometric;
    if (o_.patchmatch.geometric && !sources_[r].empty()) {
      const Problem p = ProblemOf(r, views);
      std::vector<std::shared_ptr<const DepthMap>> held;
      std::vector<const DepthMap*> source_maps;
      for (const int s : sources_[r]) {
        held.push_back(maps.Get(s));
        source_maps.push_back(held.back().get());
      }
      map = RefineGeometric(p.problem, photometric, source_maps, o_.patchmatch);
    }
    const std::string path = layout.RawDepth(input.views[view].name);
    WriteDepthMap(Prepared(path), map);
    Record(kRaw, view, path);
    progress.Advance();
  }
  return all;
}

bool DenseSteps::FilterDepthMaps(MvsSummary& summary) {
  Refresh();
  LruCache<DepthMap> raw([&](int v) { return LoadMap(layout.RawDepth(input.views[v].name)); },
                         static_cast<std::size_t>(2 * o_.neighbours + 2));
  Progress progress(tool_.progress, "mvs", "multi-view check", references.size());
  bool all = true;
  for (std::size_t r = 0; r < references.size(); ++r) {
    const int view = references[r];
    const DenseView& v = input.views[view];
    bool ready = Done(kRaw, view);
    for (const int n : neighbours_[r]) ready = ready && Done(kRaw, n);
    if (!ready || Done(kFiltered, view)) {
      all = all && ready;  // a map whose inputs are missing waits for another --image-range
      progress.Advance();
      continue;
    }
    std::vector<std::shared_ptr<const DepthMap>> held;
    std::vector<NeighbourMap> neighbours;
    for (const int n : neighbours_[r]) {
      held.push_back(raw.Get(n));
      neighbours.emplace_back(&input.views[n], held.back().get());
    }
    DepthMap map = *raw.Get(view);
    const DepthFilterCounts counts = FilterDepthMap(map, v, neighbours, o_.filter);
    summary.raw_pixels += counts.before;
    summary.filtered_pixels += counts.after;
    spdlog::debug("mvs: {}: {} depths, {} contradicted, {} unsupported, {} too deep, {} kept",
                  v.name, counts.before, counts.contradicted, counts.unsupported, counts.too_deep,
                  counts.after);
    WriteColmapDepthMap(Prepared(layout.ColmapDepth(v.name)), map);
    WriteColmapNormalMap(Prepared(layout.ColmapNormal(v.name)), map);
    const std::string path = layout.Depth(v.name);
    WriteDepthMap(Prepared(path), map);
    Record(kFiltered, view, path);
    progress.Advance();
  }
  if (!all) {
    spdlog::info("mvs: the multi-view check of some maps waits for their neighbours' depth maps "
                 "(other --image-range runs)");
  }
  return all;
}

bool DenseSteps::Fuse(MvsSummary& summary) {
  Refresh();
  for (const int view : references) {
    if (!Done(kFiltered, view)) return false;
  }
  std::vector<FusionView> order;
  for (std::size_t r = 0; r < references.size(); ++r) {
    FusionView f;
    f.view = references[r];
    f.neighbours = neighbours_[r];
    f.images.push_back(static_cast<std::uint32_t>(f.view));
    const int partner = input.views[f.view].partner;
    if (engine == "stereo" && partner >= 0) f.images.push_back(static_cast<std::uint32_t>(partner));
    order.push_back(std::move(f));
  }
  const ViewLoader load = [&](int v) {
    auto loaded = std::make_shared<LoadedView>();
    const DenseView& view = input.views[v];
    loaded->map = ReadDepthMap(layout.Depth(view.name));
    const Image image = ReadImage(layout.Image(view.name));
    for (const auto& [what, w, h] : {std::tuple{layout.Depth(view.name), loaded->map.width, loaded->map.height},
                                     std::tuple{layout.Image(view.name), image.Width(), image.Height()}}) {
      if (w != view.camera.width || h != view.camera.height) {
        throw BadInput(what + ": " + std::to_string(w) + " x " + std::to_string(h) + " pixels, "
                       "not its undistorted camera's " + std::to_string(view.camera.width) + " x " +
                       std::to_string(view.camera.height) + " (replaced after benthic-mvs wrote "
                       "it?): rerun with --force");
      }
    }
    loaded->image = RgbOf(image);
    return std::shared_ptr<const LoadedView>(loaded);
  };
  FusionOptions fusion = o_.fusion;
  fusion.depth_tolerance = o_.filter.depth_tolerance;  // one --depth-tolerance for both
  PointCloud cloud =
      FuseDepthMaps(input.views, order, load, fusion, tool_.progress, &summary.fusion);
  WritePointCloud(layout.Fused(), cloud, {"benthic-mvs " + engine + " engine"});
  WriteVisibility(layout.FusedVisibility(), cloud);
  return true;
}

}  // namespace benthic
