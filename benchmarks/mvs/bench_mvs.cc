// bench_mvs: the figures of benchmarks/mvs/run.sh that need benthic's own code.
//
//   bench_mvs depth PROJECT SURVEY [raw|filtered]
//     every left depth map of PROJECT/dense/depth (or depth/raw) against SURVEY/gt/depth;
//     prints one line of JSON: completeness and the share within 1 % of the depth over the
//     pixels of all maps, and the mean of the maps' median relative errors; with --per-map, a
//     line per map and a picture of each map's errors in PROJECT/dense/errors-*.png.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/project.h"
#include "benthic/image/depth_map.h"
#include "benthic/image/image_io.h"
#include "benthic/mvs/depth_accuracy.h"
#include "benthic/mvs/workspace.h"

namespace fs = std::filesystem;
using namespace benthic;

namespace {

// A picture of one map's errors: green within 1 %, yellow within 5 %, red beyond, blue where the
// truth has a depth and the map none, black where the truth has none.
void WriteErrorPicture(const std::string& path, const DepthMap& map, const Camera& pinhole,
                       const DepthMap& truth, const Camera& source) {
  const DepthMap resampled = TrueDepthInView(pinhole, truth, source);
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(map.width) * map.height, 0);
  for (std::size_t k = 0; k < map.depth.size(); ++k) {
    const float t = resampled.depth[k], e = map.depth[k];
    if (!std::isfinite(t)) continue;
    std::uint8_t* out = &rgb[3 * k];
    if (!std::isfinite(e)) {
      out[2] = 255;
      continue;
    }
    const double r = std::abs(e - t) / t;
    out[0] = r <= 0.01 ? 0 : 255;
    out[1] = r <= 0.05 ? 200 : 0;
  }
  WriteImage8(path, rgb.data(), map.width, map.height, 3);
}

int Depth(const std::string& project_dir, const std::string& survey, const std::string& kind,
          bool per_map) {
  const Project project = Project::Open(project_dir);
  const DenseInput input = ReadDenseInput(project);
  std::size_t truth = 0, estimated = 0, within = 0, maps = 0;
  std::vector<double> medians;
  double sum_median = 0;
  for (const DenseView& v : input.views) {
    const fs::path depth = fs::path(project_dir) / "dense" / "depth" /
                           (kind == "raw" ? "raw" : "") / (v.name + ".depth");
    if (!v.left || !fs::exists(depth)) continue;
    const std::string frame = fs::path(v.name).stem().string();
    const DepthMap truth_map = ReadDepthImage(survey + "/gt/depth/" + frame + ".tif");
    const DepthMap map = ReadDepthMap(depth.string());
    const DepthAccuracy a = CompareWithTrueDepth(map, v.camera, truth_map, v.source_camera);
    if (per_map) {
      WriteErrorPicture(project_dir + "/dense/errors-" + kind + "-" + frame + ".png", map,
                        v.camera, truth_map, v.source_camera);
    }
    truth += a.true_pixels;
    estimated += a.estimated;
    within += static_cast<std::size_t>(a.within_1_percent * a.estimated + 0.5);
    sum_median += a.median_relative;
    ++maps;
    if (per_map) {
      std::printf("{\"map\":\"%s\",\"completeness\":%.4f,\"median_relative\":%.6f,"
                  "\"within_1_percent\":%.4f}\n", v.name.c_str(), a.completeness,
                  a.median_relative, a.within_1_percent);
    }
  }
  if (maps == 0) throw BadInput(project_dir + ": no depth maps in dense/depth");
  std::printf("{\"maps\":%zu,\"kind\":\"%s\",\"completeness\":%.4f,\"mean_of_medians\":%.6f,"
              "\"within_1_percent\":%.4f}\n", maps, kind.c_str(),
              truth > 0 ? static_cast<double>(estimated) / truth : 0.0, sum_median / maps,
              estimated > 0 ? static_cast<double>(within) / estimated : 0.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() >= 3 && args[0] == "depth") {
      const std::string kind = args.size() >= 4 && args[3] != "--per-map" ? args[3] : "filtered";
      const bool per_map = args.back() == "--per-map";
      return Depth(args[1], args[2], kind, per_map);
    }
    std::fprintf(stderr, "usage: bench_mvs depth PROJECT SURVEY [raw|filtered] [--per-map]\n");
    return 2;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "bench_mvs: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mvs: %s\n", e.what());
    return 1;
  }
}
