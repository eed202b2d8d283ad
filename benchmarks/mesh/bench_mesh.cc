// The exact inputs of benchmarks/mesh: an oriented cloud sampled from a known mesh (benthic-
// synth's gt/mesh.ply) with Gaussian noise along the normal and the spacing as each point's
// scale (mesh/surface_samples.h), written as a PLY cloud for benthic-mesh --points and colmap.
//   bench_mesh --mesh gt/mesh.ply --spacing 0.002 --noise 0.001 --out cloud.ply [--seed 1]
//              [--no-scale]   (leave the scale out, as a COLMAP fused.ply has none)
//   bench_mesh --mesh gt/mesh.ply --count 4000000 ...   (the spacing that gives about this many)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "benthic/eval/sampling.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/mesh/surface_samples.h"

int main(int argc, char** argv) {
  std::string mesh_path, out;
  benthic::SurfaceSampling sampling;
  bool scale = true;
  double count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--mesh") mesh_path = value();
    else if (a == "--out") out = value();
    else if (a == "--spacing") sampling.spacing = std::stod(value());
    else if (a == "--noise") sampling.noise = std::stod(value());
    else if (a == "--seed") sampling.seed = std::stoull(value());
    else if (a == "--count") count = std::stod(value());
    else if (a == "--no-scale") scale = false;
    else {
      std::fprintf(stderr, "bench_mesh: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (mesh_path.empty() || out.empty()) {
    std::fprintf(stderr, "usage: bench_mesh --mesh M.ply --spacing S --noise N --out C.ply\n");
    return 2;
  }
  benthic::Model mesh;
  static_cast<benthic::TriangleMesh&>(mesh) = benthic::ReadMeshPly(mesh_path);
  const double area = benthic::SurfaceArea(mesh);
  if (count > 0) sampling.spacing = std::sqrt(area / count);
  benthic::PointCloud cloud = benthic::SampleOrientedPoints(mesh, sampling);
  if (!scale) cloud.scales.clear();
  benthic::WritePointCloud(out, cloud, {"bench_mesh: " + mesh_path + " sampled"});
  std::printf("%zu points, spacing %g m, noise %g m, over %.4f m^2\n", cloud.size(), sampling.spacing,
              sampling.noise, area);
  return 0;
}
