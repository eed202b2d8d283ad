// Speed of benthic-eval's distance step: 1 million model samples against a ground truth of about
// 1 million triangles (a rugged 708 x 708 terrain, 2 x 708^2 = 1.0 M triangles), with the
// steps around it (PLY reading, the manifold check, ICP). Fixed seeds; prints one line per step.
//   bench_eval [--threads N] [--samples N] [--grid N] [--scratch DIR]
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include "benthic/eval/icp.h"
#include "benthic/eval/model.h"
#include "benthic/eval/sampling.h"
#include "benthic/eval/statistics.h"
#include "benthic/eval/surface.h"

namespace {

using benthic::Model;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

Model Terrain(int n) {
  Model m;
  m.path = "terrain";
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = 4.0 * i / n, y = 3.0 * j / n;
      m.vertices.emplace_back(x, y, 0.15 * std::sin(3.1 * x) * std::cos(2.3 * y) +
                                        0.04 * std::sin(17 * x + 5 * y) + 0.01 * std::cos(41 * y));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.faces.emplace_back(a, b, d);
      m.faces.emplace_back(a, d, c);
    }
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, grid = 708;
  std::size_t samples = 1000000;
  std::string scratch = "/tmp";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--samples")) samples = std::strtoul(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--grid")) grid = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--scratch")) scratch = argv[i + 1];
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const Model gt = Terrain(grid);
  std::printf("ground truth: %zu triangles, %zu vertices; %d threads\n", gt.faces.size(),
              gt.vertices.size(), threads);

  // The model: the ground truth displaced by a few millimetres of smooth noise, sampled.
  Model model = Terrain(grid / 2);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.003);
  for (auto& v : model.vertices) v.z() += noise(rng);
  auto start = Clock::now();
  const benthic::SurfaceSamples s = benthic::SampleSurface(model, samples - model.vertices.size(), 1);
  std::printf("sample %zu model points: %.2f s\n", s.points.size(), Seconds(start));

  const std::string ply = scratch + "/bench_eval_gt.ply";
  benthic::WriteMeshPly(ply, gt);
  start = Clock::now();
  const Model read = benthic::ReadModel(ply);
  std::printf("read the %.0f MB ground-truth PLY: %.2f s\n",
              std::filesystem::file_size(ply) / 1e6, Seconds(start));
  std::filesystem::remove(ply);
  start = Clock::now();
  benthic::CheckManifoldMesh(read);
  std::printf("manifold check (CGAL is_polygon_soup_a_polygon_mesh): %.2f s\n", Seconds(start));

  const auto total = Clock::now();
  start = Clock::now();
  const benthic::TriangleSurface surface(gt);
  const double build = Seconds(start);
  start = Clock::now();
  const std::vector<benthic::SurfaceHit> hits = surface.Closest(s.points);
  const double query = Seconds(start);
  std::vector<double> d;
  d.reserve(hits.size());
  for (const auto& h : hits) d.push_back(h.distance);
  const benthic::ErrorStats stats = benthic::Summarise(d);
  std::printf("AABB tree build: %.2f s; %zu closest-point queries: %.2f s (%.2f M/s); "
              "distance step total %.2f s\n",
              build, hits.size(), query, hits.size() / query / 1e6, Seconds(total));
  std::printf("distances: mean %.5f m, median %.5f m, max %.5f m\n", stats.mean, stats.median,
              stats.max);

  start = Clock::now();
  benthic::IcpOptions icp;
  std::vector<Eigen::Vector3d> subset;
  for (std::size_t k = 0; k < 50000; ++k) subset.push_back(s.points[k * s.points.size() / 50000]);
  const benthic::IcpResult r = benthic::RefineAlignment(surface, subset, benthic::Sim3d(), icp);
  std::printf("ICP on 50000 points: %d iterations, %.2f s\n", r.iterations, Seconds(start));
  return 0;
}
