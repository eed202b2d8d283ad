#include "pm_propagation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>

namespace benthic::pm {
namespace {

struct Offset {
  int dx, dy;
};
using Group = std::vector<Offset>;

// The 8 groups for the neighbour above, rotated by quarter turns.
std::vector<Group> NeighbourGroups() {
  const Group near_up = {{0, -1}, {-1, -2}, {1, -2}, {0, -3}};
  const Group far_up = {{0, -5}, {0, -7}, {0, -9}, {0, -11}, {0, -13}, {0, -15}};
  std::vector<Group> groups;
  for (const Group& up : {near_up, far_up}) {
    for (int turn = 0; turn < 4; ++turn) {
      Group g;
      for (Offset o : up) {
        for (int t = 0; t < turn; ++t) o = {-o.dy, o.dx};
        g.push_back(o);
      }
      groups.push_back(g);
    }
  }
  return groups;
}

const std::vector<Group>& Groups() {
  static const std::vector<Group> groups = NeighbourGroups();
  return groups;
}

std::uint64_t Stream(const SweepSettings& s) { return static_cast<std::uint64_t>(s.pass * 64 + s.level); }

// The best plane of one pixel while a sweep tries candidates.
struct Candidate {
  float depth, cost;
  Eigen::Vector3f normal;
};

class PixelSearch {
 public:
  PixelSearch(const PlaneField& planes, const PlaneCost& cost, const SweepSettings& settings,
              const RefWindow& window)
      : planes_(planes), cost_(cost), s_(settings), window_(window),
        ray_(cost.Camera().Ray(window.x, window.y)),
        index_(static_cast<std::size_t>(window.y) * planes.width + window.x),
        best_{planes.depth[index_], 0, planes.Normal(index_)} {
    best_.cost = cost.EvaluateAll(window, best_.depth, best_.normal, &views_);
  }

  const Candidate& Best() const { return best_; }

  void Try(float depth, const Eigen::Vector3f& normal) {
    if (!(depth >= s_.depth_min && depth <= s_.depth_max) || !Faces(normal, ray_, s_.min_cos)) {
      return;
    }
    const float c = views_.count > 0 ? cost_.EvaluateOn(window_, depth, normal, views_, best_.cost)
                                     : cost_.Evaluate(window_, depth, normal, best_.cost);
    if (c < best_.cost) best_ = {depth, c, normal};
  }

  void Propagate() {
    for (const Group& group : Groups()) {
      long chosen = -1;
      float chosen_cost = 0;
      for (const Offset& o : group) {
        const int x = window_.x + o.dx, y = window_.y + o.dy;
        if (x < 0 || y < 0 || x >= planes_.width || y >= planes_.height) continue;
        const std::size_t j = static_cast<std::size_t>(y) * planes_.width + x;
        if (chosen < 0 || planes_.cost[j] < chosen_cost) {
          chosen = static_cast<long>(j);
          chosen_cost = planes_.cost[j];
        }
      }
      if (chosen >= 0) TryNeighbour(static_cast<std::size_t>(chosen));
    }
  }

  void Refine() {
    PixelRng rng(s_.seed, Stream(s_), static_cast<std::uint64_t>(s_.iteration) + 1, index_);
    Try(RandomDepth(rng, s_.depth_min, s_.depth_max), RandomNormal(rng, ray_, s_.min_cos));
    const Candidate b = best_;
    Try(PerturbDepth(rng, b.depth), PerturbNormal(rng, b.normal));
    Try(PerturbDepth(rng, best_.depth), best_.normal);
    Try(best_.depth, PerturbNormal(rng, best_.normal));
  }

 private:
  void TryNeighbour(std::size_t j) {
    const int x = static_cast<int>(j % planes_.width), y = static_cast<int>(j / planes_.width);
    const Eigen::Vector3f normal = planes_.Normal(j);
    const float depth =
        PlaneDepthOnRay(planes_.depth[j] * cost_.Camera().Ray(x, y), normal, ray_);
    if (normal == best_.normal && std::abs(depth - best_.depth) <= 1e-6f * best_.depth) return;
    Try(depth, normal);
  }
  float PerturbDepth(PixelRng& rng, float depth) const {
    return depth * (1 + s_.depth_perturbation * rng.Symmetric());
  }
  Eigen::Vector3f PerturbNormal(PixelRng& rng, const Eigen::Vector3f& normal) const {
    const float e = s_.normal_perturbation;
    const Eigen::Vector3f shift(e * rng.Symmetric(), e * rng.Symmetric(), e * rng.Symmetric());
    return (normal + shift).normalized();
  }

  const PlaneField& planes_;
  const PlaneCost& cost_;
  const SweepSettings& s_;
  const RefWindow& window_;
  const Eigen::Vector3f ray_;
  const std::size_t index_;
  ViewSet views_;  // the best views of the pixel's plane: candidates are judged on them
  Candidate best_;
};

void Sweep(PlaneField* planes, const PlaneCost& cost, const SweepSettings& settings, int colour) {
  tbb::parallel_for(tbb::blocked_range<int>(0, planes->height), [&](const tbb::blocked_range<int>& rows) {
    RefWindow window;
    for (int y = rows.begin(); y < rows.end(); ++y) {
      for (int x = (y + colour) % 2; x < planes->width; x += 2) {
        const std::size_t i = static_cast<std::size_t>(y) * planes->width + x;
        cost.Prepare(x, y, &window);
        if (!window.textured) {
          planes->cost[i] = kNoCost;
          continue;
        }
        PixelSearch search(*planes, cost, settings, window);
        search.Propagate();
        search.Refine();
        const Candidate& best = search.Best();
        planes->Set(i, best.depth, best.normal, best.cost);
      }
    }
  });
}

}  // namespace

void RandomPlanes(PlaneField* planes, const Pinhole& camera, const SweepSettings& settings) {
  tbb::parallel_for(0, planes->height, [&](int y) {
    for (int x = 0; x < planes->width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * planes->width + x;
      PixelRng rng(settings.seed, Stream(settings), 0, i);
      const float depth = RandomDepth(rng, settings.depth_min, settings.depth_max);
      planes->Set(i, depth, RandomNormal(rng, camera.Ray(x, y), settings.min_cos), kNoCost);
    }
  });
}

void EvaluatePlanes(PlaneField* planes, const PlaneCost& cost) {
  tbb::parallel_for(tbb::blocked_range<int>(0, planes->height), [&](const tbb::blocked_range<int>& rows) {
    RefWindow window;
    for (int y = rows.begin(); y < rows.end(); ++y) {
      for (int x = 0; x < planes->width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * planes->width + x;
        cost.Prepare(x, y, &window);
        planes->cost[i] = cost.Evaluate(window, planes->depth[i], planes->Normal(i));
      }
    }
  });
}

void SplatSeeds(PlaneField* planes, const PlaneCost& cost,
                const std::vector<Eigen::Vector3f>& seeds, int radius,
                const SweepSettings& settings) {
  const Pinhole& camera = cost.Camera();
  RefWindow window;
  for (const Eigen::Vector3f& seed : seeds) {
    if (!(seed.z() >= settings.depth_min && seed.z() <= settings.depth_max)) continue;
    const Eigen::Vector3f normal = -seed.normalized();
    const int px = static_cast<int>(std::floor(camera.fx * seed.x() / seed.z() + camera.cx));
    const int py = static_cast<int>(std::floor(camera.fy * seed.y() / seed.z() + camera.cy));
    for (int y = py - radius; y <= py + radius; ++y) {
      for (int x = px - radius; x <= px + radius; ++x) {
        if (x < 0 || y < 0 || x >= planes->width || y >= planes->height) continue;
        const float depth = PlaneDepthOnRay(seed, normal, camera.Ray(x, y));
        if (!(depth >= settings.depth_min && depth <= settings.depth_max)) continue;
        cost.Prepare(x, y, &window);
        const std::size_t i = static_cast<std::size_t>(y) * planes->width + x;
        const float c = cost.Evaluate(window, depth, normal, planes->cost[i]);
        if (c < planes->cost[i]) planes->Set(i, depth, normal, c);
      }
    }
  }
}

void Iterate(PlaneField* planes, const PlaneCost& cost, const SweepSettings& settings) {
  Sweep(planes, cost, settings, 0);
  Sweep(planes, cost, settings, 1);
}

}  // namespace benthic::pm
