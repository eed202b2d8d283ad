// Colour correction, measured on a benthic-synth survey (quality against the albedo ground
// truth) and on any folder of images (speed against OpenImageIO's decode + encode floor).
//
//   bench_colour quality SURVEY PROJECT   SURVEY from benthic-synth, PROJECT after benthic-colour
//   bench_colour speed FOLDER             every image in FOLDER, one thread
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "benthic/camera/calibration.h"
#include "benthic/colour/greyworld.h"
#include "benthic/image/image.h"
#include "benthic/water/water.h"

namespace fs = std::filesystem;
using namespace benthic;

namespace {

// Mean angle in degrees between the RGB vectors of `a` and of the albedo, over pixels where
// both have colour.
double MeanAngularError(const std::vector<float>& a, int channels_a, const Image& albedo) {
  double sum = 0;
  long n = 0;
  const auto& b = albedo.Pixels();
  const std::size_t pixels = b.size() / albedo.Channels();
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = &a[i * channels_a];
    const float* q = &b[i * albedo.Channels()];
    const double na = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double nb = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (na < 1e-4 || nb < 1e-4) continue;
    const double cosine = (p[0] * q[0] + p[1] * q[1] + p[2] * q[2]) / (na * nb);
    sum += std::acos(std::clamp(cosine, -1.0, 1.0));
    ++n;
  }
  return n ? sum / n * 180.0 / 3.14159265358979 : 0.0;
}

void Linearise(Image& image, double gamma) {
  for (float& v : image.Pixels()) v = std::pow(std::max(v, 0.0f), static_cast<float>(gamma));
}

int Quality(const fs::path& survey, const fs::path& project) {
  const YAML::Node scene = YAML::LoadFile((survey / "scene.yaml").string());
  const double gamma = scene["sensor"]["gamma"].as<double>();
  const double exposure = scene["sensor"]["exposure"].as<double>();
  const WaterProperties water = WaterPreset(scene["water"]["name"].as<std::string>());
  const StereoRig truth = ReadStereoCalibration({(survey / "gt/true_calibration.yaml").string()}, "m");
  const Camera& camera = truth.left;
  double raw_sum = 0, corrected_sum = 0, restored_sum = 0;
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(survey / "left")) {
    const std::string stem = entry.path().stem().string();
    Image albedo = ReadImage((survey / "gt/albedo" / (stem + ".png")).string());
    Image raw = ReadImage(entry.path().string());
    Image corrected = ReadImage((project / "images/colour/left" / entry.path().filename()).string());
    const Image depth = ReadImage((survey / "gt/depth" / (stem + ".tif")).string());
    Linearise(albedo, gamma);
    Linearise(raw, gamma);
    Linearise(corrected, gamma);
    raw_sum += MeanAngularError(raw.Pixels(), raw.Channels(), albedo);
    corrected_sum += MeanAngularError(corrected.Pixels(), corrected.Channels(), albedo);
    // The range-based inverse with the true depth: undo exposure and vignetting, then the
    // water on both paths (lights beside the camera).
    std::vector<float> range(static_cast<std::size_t>(camera.width) * camera.height);
    for (int y = 0; y < camera.height; ++y) {
      for (int x = 0; x < camera.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * camera.width + x;
        const double ray = CameraRayFromImage(camera, {x + 0.5, y + 0.5}).norm();
        range[i] = static_cast<float>(depth.Pixels()[i] * ray);
        const double scale = exposure * std::pow(ray, -4.0);  // signal = exposure L cos^4
        for (int c = 0; c < 3; ++c) raw.Pixels()[3 * i + c] /= static_cast<float>(scale);
      }
    }
    RestoreWithRange(raw, range, water, 1.0);
    restored_sum += MeanAngularError(raw.Pixels(), raw.Channels(), albedo);
    ++frames;
  }
  const double r = raw_sum / frames, c = corrected_sum / frames, g = restored_sum / frames;
  std::printf("%-40s frames %3d  mean angular error: raw %6.2f deg  greyworld %6.2f deg (%5.1f %% "
              "lower)  range-based %6.2f deg (%5.1f %% lower)\n",
              survey.filename().c_str(), frames, r, c, 100 * (1 - c / r), g, 100 * (1 - g / r));
  return 0;
}

int Speed(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    const auto ext = e.path().extension();
    if (ext == ".png" || ext == ".jpg" || ext == ".tif") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  const fs::path out = fs::temp_directory_path() / "bench_colour_out";
  fs::create_directories(out);
  // The floor is decoding and re-encoding each image as it is; the correction's cost is the
  // statistics and the transform (its output encodes at about the floor's speed, but not
  // exactly: its content differs, so it is timed apart). Best of three passes.
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  double floor = 1e30, correction = 1e30;
  for (int repeat = 0; repeat < 3; ++repeat) {
    double f = 0, c = 0;
    for (const auto& path : files) {
      auto t = Clock::now();
      Image image = ReadImage(path.string());
      WriteImage((out / path.filename()).string(), image);
      f += seconds(t);
      t = Clock::now();
      ChannelStats stats;
      stats.Add(image, {});
      ApplyTransform(GreyworldTransform(stats, {}, 0.5, 0.2), image);
      c += seconds(t);
    }
    floor = std::min(floor, f);
    correction = std::min(correction, c);
  }
  std::printf("%-40s %4zu images  decode+encode %7.1f images/s  correction alone %8.1f images/s  "
              "cost on top of the floor %5.1f %%\n",
              folder.string().c_str(), files.size(), files.size() / floor,
              files.size() / correction, 100 * correction / floor);
  fs::remove_all(out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "quality" && argc == 4) return Quality(argv[2], argv[3]);
    if (mode == "speed" && argc == 3) return Speed(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_colour: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: bench_colour quality SURVEY PROJECT | bench_colour speed FOLDER\n");
  return 2;
}
