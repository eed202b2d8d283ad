// FSSR on clouds sampled from a ground-truth mesh (benchmarks/mesh/run.sh).
//
//   bench_fssr sample --gt gt/mesh.ply --out DIR [--spacing 0.002] [--noise 0.001]
//                     [--scale 0.002] [--x-max X] [--seed 1]
//     Samples the truth uniformly by area, one point per spacing^2 on average (only the faces
//     whose centroid has x < X, when given), moves each point along its face's normal by
//     Gaussian noise of `noise` metres, gives it the face's normal, the scale `scale` and the
//     mesh's colour there. Writes DIR/cloud.ply (benthic's properties), DIR/cloud-mve.ply (the
//     same with the scale as MVE's `value`, for fssrecon) and DIR/gt.ply (the faces sampled:
//     the truth to measure against).
//   bench_fssr run --cloud DIR/cloud.ply --out mesh.ply [--threads N] [--refine-steps N]
//     Reads the cloud, runs ReconstructFssr and writes the mesh; prints the time of each step
//     and the counts as "key value" lines (run.sh measures the peak memory around it).
#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include "benthic/core/logging.h"
#include "benthic/geometry/ply.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mesh/fssr.h"

namespace {

using namespace benthic;

std::string Arg(int argc, char** argv, const char* name, const std::string& fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], name)) return argv[i + 1];
  }
  return fallback;
}

// The mesh without the vertices no face uses.
TriangleMesh UsedPart(const TriangleMesh& mesh) {
  std::vector<int> index(mesh.vertices.size(), -1);
  TriangleMesh used;
  for (const Eigen::Vector3i& f : mesh.faces) {
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      if (index[f[k]] < 0) {
        index[f[k]] = static_cast<int>(used.vertices.size());
        used.vertices.push_back(mesh.vertices[f[k]]);
        if (mesh.HasColour()) used.colours.push_back(mesh.colours[f[k]]);
      }
      g[k] = index[f[k]];
    }
    used.faces.push_back(g);
  }
  return used;
}

int Sample(int argc, char** argv) {
  const std::string out = Arg(argc, argv, "--out", "");
  const TriangleMesh gt = ReadMeshPly(Arg(argc, argv, "--gt", ""));
  const double spacing = std::stod(Arg(argc, argv, "--spacing", "0.002"));
  const double noise = std::stod(Arg(argc, argv, "--noise", "0.001"));
  const float scale = std::stof(Arg(argc, argv, "--scale", "0.002"));
  const double x_max = std::stod(Arg(argc, argv, "--x-max", "1e30"));
  std::mt19937_64 rng(std::stoull(Arg(argc, argv, "--seed", "1")));
  TriangleMesh kept;
  kept.vertices = gt.vertices;
  kept.colours = gt.colours;
  std::vector<double> cumulative;
  double area = 0;
  for (const Eigen::Vector3i& f : gt.faces) {
    const Eigen::Vector3d &a = gt.vertices[f[0]], &b = gt.vertices[f[1]], &c = gt.vertices[f[2]];
    if ((a + b + c).x() / 3 >= x_max) continue;
    kept.faces.push_back(f);
    area += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(area);
  }
  const std::size_t n = static_cast<std::size_t>(area / (spacing * spacing));
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> gauss(0, noise);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = std::lower_bound(cumulative.begin(), cumulative.end(), unit(rng) * area) - cumulative.begin();
    const Eigen::Vector3i& f = kept.faces[std::min(k, kept.faces.size() - 1)];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d &a = gt.vertices[f[0]], &b = gt.vertices[f[1]], &c = gt.vertices[f[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    cloud.positions.push_back(a + u * (b - a) + v * (c - a) + gauss(rng) * normal);
    cloud.normals.push_back(normal.cast<float>());
    cloud.scales.push_back(scale);
    if (gt.HasColour()) {
      cloud.colours.push_back(((1 - u - v) * gt.colours[f[0]] + u * gt.colours[f[1]] + v * gt.colours[f[2]]).cwiseMin(1.0f));
    }
  }
  std::filesystem::create_directories(out);
  WritePointCloud(out + "/cloud.ply", cloud);
  PlyData mve = ReadPly(out + "/cloud.ply");
  for (PlyProperty& p : mve.elements[0].properties) {
    if (p.name == "scale") p.name = "value";
  }
  WritePly(out + "/cloud-mve.ply", mve);
  WriteMeshPly(out + "/gt.ply", UsedPart(kept));
  std::printf("points %zu\narea_m2 %.4f\n", cloud.size(), area);
  return 0;
}

int Run(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const PointCloud cloud = ReadPointCloud(Arg(argc, argv, "--cloud", ""));
  const double read_s = std::chrono::duration<double>(Clock::now() - start).count();
  FssrOptions options;
  options.threads = std::stoi(Arg(argc, argv, "--threads", "0"));
  options.refine_steps = std::stoi(Arg(argc, argv, "--refine-steps", std::to_string(options.refine_steps)));
  FssrStats stats;
  const auto fssr_start = Clock::now();
  const TriangleMesh mesh = ReconstructFssr(cloud, options, NoProgress(), &stats);
  const double fssr_s = std::chrono::duration<double>(Clock::now() - fssr_start).count();
  WriteMeshPly(Arg(argc, argv, "--out", "mesh.ply"), mesh);
  std::printf("points %zu\nread_s %.2f\nfssr_s %.2f\n", cloud.size(), read_s, fssr_s);
  std::printf("octree_s %.2f\ncorners_s %.2f\nsurface_s %.2f\nvertices_s %.2f\nmesh_s %.2f\n",
              stats.octree_s, stats.corners_s, stats.surface_s, stats.vertices_s, stats.mesh_s);
  std::printf("finest_level %d\nfinest_node_mm %.3f\noctree_nodes %zu\nleaves %zu\ncorners %zu\n",
              stats.finest_level, 1000 * stats.finest_node, stats.octree_nodes, stats.leaves, stats.leaf_corners);
  std::printf("faces_before %zu\nfaces %zu\nvertices %zu\n", stats.faces_before_confidence, stats.faces, stats.vertices);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  SetUpLogging("warn");
  if (argc >= 2 && !std::strcmp(argv[1], "sample")) return Sample(argc, argv);
  if (argc >= 2 && !std::strcmp(argv[1], "run")) return Run(argc, argv);
  std::fprintf(stderr, "usage: bench_fssr sample|run ... (see the comment at the top of bench_fssr.cc)\n");
  return 2;
}
