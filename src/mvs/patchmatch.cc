#include "benthic/mvs/patchmatch.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "benthic/core/error.h"
#include "pm_cost.h"
#include "pm_propagation.h"
#include "pm_pyramid.h"

namespace benthic {
namespace {

constexpr int kMinLevelSize = 16;  // no pyramid level smaller than this on a side
constexpr double kDegree = M_PI / 180;

std::string NameOf(const MvsView& view) {
  return view.name.empty() ? "image " + IdText(view.image_id) : view.name;
}

void CheckView(const MvsView* view, const std::string& role) {
  Ensure(view != nullptr, "PatchMatch: the " + role + " is missing");
  const std::string what = "PatchMatch: the " + role + " " + NameOf(*view);
  Ensure(view->camera.model == CameraModel::kPinhole && view->camera.params.size() == 4,
         what + " is not a PINHOLE camera");
  Ensure(view->width >= 2 && view->height >= 2 && view->camera.width == view->width &&
             view->camera.height == view->height,
         what + " has a camera of another size than its image");
  Ensure(view->grey.size() == static_cast<std::size_t>(view->width) * view->height,
         what + " has " + std::to_string(view->grey.size()) + " grey values for " +
             std::to_string(view->width) + " x " + std::to_string(view->height) + " pixels");
  Ensure(std::all_of(view->grey.begin(), view->grey.end(),
                     [](float g) { return g >= 0 && g <= 1; }),
         what + " has grey values outside [0, 1]");
}

void CheckProblem(const PatchMatchProblem& p) {
  CheckView(p.reference, "reference view");
  const std::string name = NameOf(*p.reference);
  Ensure(!p.sources.empty() && p.sources.size() <= static_cast<std::size_t>(pm::kMaxViews),
         "PatchMatch: reference " + name + " has " + std::to_string(p.sources.size()) +
             " source views; give 1 to " + std::to_string(pm::kMaxViews));
  for (const MvsView* source : p.sources) {
    CheckView(source, "source view of " + name);
    Ensure(source != p.reference, "PatchMatch: reference " + name + " is among its sources");
  }
  Ensure(std::isfinite(p.depth_min) && std::isfinite(p.depth_max) && p.depth_min > 0 &&
             p.depth_max > p.depth_min,
         "PatchMatch: reference " + name + " has the empty depth range [" +
             std::to_string(p.depth_min) + ", " + std::to_string(p.depth_max) + "]");
}

int LevelCount(const PatchMatchProblem& p, int levels) {
  int count = pm::LevelCount(*p.reference, levels, kMinLevelSize);
  for (const MvsView* source : p.sources) {
    count = std::min(count, pm::LevelCount(*source, levels, kMinLevelSize));
  }
  return count;
}

std::vector<Rigid3d> SourcesFromReference(const PatchMatchProblem& p) {
  const Rigid3d ref_from_world = p.reference->cam_from_world;
  std::vector<Rigid3d> poses;
  for (const MvsView* source : p.sources) {
    poses.push_back(source->cam_from_world * ref_from_world.Inverse());
  }
  return poses;
}

std::vector<Eigen::Vector3f> SeedsInCamera(const PatchMatchProblem& p) {
  std::vector<Eigen::Vector3f> seeds;
  for (const Eigen::Vector3d& point : p.seeds) {
    seeds.push_back((p.reference->cam_from_world * point).cast<float>());
  }
  return seeds;
}

// The settings of iteration `step` of a pass's schedule: perturbations halve at every step.
pm::SweepSettings Settings(const PatchMatchProblem& p, const PatchMatchOptions& o, int pass,
                           int level, int step) {
  pm::SweepSettings s;
  s.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(o.seed));
  s.pass = pass;
  s.level = level;
  s.iteration = step;
  s.depth_min = p.depth_min;
  s.depth_max = p.depth_max;
  s.min_cos = static_cast<float>(std::cos(o.max_incidence_deg * kDegree));
  const double shrink = std::ldexp(1.0, -step);
  s.depth_perturbation = static_cast<float>(o.depth_perturbation * shrink);
  s.normal_perturbation = static_cast<float>(o.normal_perturbation_deg * kDegree * shrink);
  return s;
}

void Search(pm::PlaneField* planes, const pm::PlaneCost& cost, const PatchMatchProblem& p,
            const PatchMatchOptions& o, int pass, int level, int first_step, int iterations) {
  pm::EvaluatePlanes(planes, cost);
  pm::SplatSeeds(planes, cost, SeedsInCamera(p), o.seed_radius, Settings(p, o, pass, level, 0));
  for (int i = 0; i < iterations; ++i) {
    pm::Iterate(planes, cost, Settings(p, o, pass, level, first_step + i));
  }
}

DepthMap ToDepthMap(const pm::PlaneField& planes, const PatchMatchProblem& p,
                    double max_cost) {
  DepthMap map;
  map.width = planes.width;
  map.height = planes.height;
  map.image_id = p.reference->image_id;
  map.image_name = p.reference->name;
  map.depth_min = p.depth_min;
  map.depth_max = p.depth_max;
  map.depth.assign(planes.Size(), NAN);
  map.normals.assign(3 * planes.Size(), NAN);
  map.confidence.assign(planes.Size(), 0.f);
  for (std::size_t i = 0; i < planes.Size(); ++i) {
    const float cost = planes.cost[i];
    if (!(cost <= max_cost)) continue;
    map.depth[i] = planes.depth[i];
    map.normals[3 * i] = planes.nx[i];
    map.normals[3 * i + 1] = planes.ny[i];
    map.normals[3 * i + 2] = planes.nz[i];
    map.confidence[i] = std::clamp(1 - cost, 0.f, 1.f);
  }
  return map;
}

// The photometric map's planes where it has them (with their normals when it has those and
// they face the camera), random ones elsewhere.
void TakePlanes(const DepthMap& map, const pm::SweepSettings& s, const pm::Pinhole& camera,
                pm::PlaneField* planes) {
  pm::RandomPlanes(planes, camera, s);
  for (int y = 0; y < planes->height; ++y) {
    for (int x = 0; x < planes->width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * planes->width + x;
      const float depth = map.depth[i];
      if (!(depth >= s.depth_min && depth <= s.depth_max)) continue;
      const Eigen::Vector3f ray = camera.Ray(x, y);
      Eigen::Vector3f normal = -ray.normalized();
      if (map.HasNormals()) {
        const Eigen::Vector3f n(map.normals[3 * i], map.normals[3 * i + 1], map.normals[3 * i + 2]);
        if (n.allFinite() && n.norm() > 0.5f && pm::Faces(n.normalized(), ray, s.min_cos)) {
          normal = n.normalized();
        }
      }
      planes->Set(i, depth, normal, pm::kNoCost);
    }
  }
}

void CheckSourceMaps(const PatchMatchProblem& p, const DepthMap& photometric,
                     const std::vector<const DepthMap*>& maps) {
  const MvsView& ref = *p.reference;
  Ensure(photometric.width == ref.width && photometric.height == ref.height &&
             photometric.depth.size() == ref.grey.size(),
         "PatchMatch: the photometric map of " + NameOf(ref) + " does not have its size");
  Ensure(maps.size() == p.sources.size(), "PatchMatch: " + std::to_string(maps.size()) +
                                              " source depth maps for " +
                                              std::to_string(p.sources.size()) + " sources");
  for (std::size_t v = 0; v < maps.size(); ++v) {
    if (maps[v] == nullptr) continue;
    const MvsView& source = *p.sources[v];
    Ensure(maps[v]->width == source.width && maps[v]->height == source.height &&
               maps[v]->depth.size() == source.grey.size(),
           "PatchMatch: the depth map of source " + NameOf(source) + " does not have its size");
  }
}

}  // namespace

DepthMap EstimatePatchMatch(const PatchMatchProblem& problem, const PatchMatchOptions& options) {
  options.Check();
  CheckProblem(problem);
  const int count = LevelCount(problem, options.levels);
  const std::vector<pm::Level> pyramid = pm::BuildPyramid(problem, count);
  const std::vector<Rigid3d> poses = SourcesFromReference(problem);
  pm::PlaneField planes;
  for (int level = count - 1; level >= 0; --level) {
    const pm::LevelView& ref = pyramid[level].reference;
    const pm::PlaneCost cost(pyramid[level], poses, options, {});
    if (level == count - 1) {
      planes = pm::PlaneField(ref.image.width, ref.image.height);
      pm::RandomPlanes(&planes, ref.camera, Settings(problem, options, 0, level, 0));
    } else {
      const pm::SweepSettings s = Settings(problem, options, 0, level, 0);
      planes = pm::UpsamplePlanes(planes, pyramid[level + 1].reference.camera, ref.image.width,
                                  ref.image.height, ref.camera, s.depth_min, s.depth_max,
                                  s.min_cos);
    }
    const bool upsampled = level < count - 1;
    const int iterations = upsampled && level == 0 ? options.fine_iterations : options.iterations;
    Search(&planes, cost, problem, options, 0, level, 0, iterations);
    if (level == 0) pm::EvaluatePlanes(&planes, cost);  // the sweeps leave upper bounds
  }
  return ToDepthMap(planes, problem, options.max_cost);
}

DepthMap RefineGeometric(const PatchMatchProblem& problem, const DepthMap& photometric,
                         const std::vector<const DepthMap*>& source_maps,
                         const PatchMatchOptions& options) {
  options.Check();
  CheckProblem(problem);
  CheckSourceMaps(problem, photometric, source_maps);
  const std::vector<pm::Level> pyramid = pm::BuildPyramid(problem, 1);
  const pm::PlaneCost cost(pyramid[0], SourcesFromReference(problem), options, source_maps);
  const pm::LevelView& ref = pyramid[0].reference;
  pm::PlaneField planes(ref.image.width, ref.image.height);
  TakePlanes(photometric, Settings(problem, options, 1, 0, 0), ref.camera, &planes);
  // The schedule goes on from the photometric pass's last iteration: its planes have settled.
  const int settled = LevelCount(problem, options.levels) > 1 ? options.fine_iterations
                                                              : options.iterations;
  Search(&planes, cost, problem, options, 1, 0, settled, options.geometric_iterations);
  pm::EvaluatePlanes(&planes, cost);  // the sweeps leave upper bounds
  return ToDepthMap(planes, problem, options.geometric_max_cost);
}

}  // namespace benthic
