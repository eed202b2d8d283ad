#include "benthic/sfm/point_colours.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/image/image.h"
#include "benthic/image/sampling.h"

namespace benthic {
namespace {

// Bilinear RGB at a pixel (COLMAP convention), clamped to the image; grey images give their one
// channel three times.
Eigen::Vector3d Sample(const Image& image, const Eigen::Vector2d& pixel) {
  const PixelGrid<float> grid = GridOf(image);
  Eigen::Vector3d rgb;
  for (int k = 0; k < 3; ++k) rgb[k] = SampleClamped(grid, pixel, std::min(k, grid.channels - 1));
  return rgb;
}

}  // namespace

int ColourPoints(Reconstruction& model, const std::map<ImageId, std::string>& paths,
                 ProgressSink& sink) {
  std::vector<const ModelImage*> images;
  for (const auto& [id, image] : model.images) images.push_back(&image);
  // Each image's samples, summed afterwards in image order: the same model gives the same
  // colours whatever order the threads finish in.
  std::vector<std::vector<std::pair<Point3DId, Eigen::Vector3d>>> samples_of(images.size());
  std::mutex mutex;
  int unreadable = 0;
  Progress progress(sink, "sfm", "point colours", images.size());
  tbb::parallel_for(std::size_t{0}, images.size(), [&](std::size_t i) {
    const ModelImage& m = *images[i];
    const auto path = paths.find(m.image_id);
    std::vector<std::pair<Point3DId, Eigen::Vector3d>>& samples = samples_of[i];
    try {
      if (path == paths.end()) throw BadInput(m.name + ": no image file is known");
      const Image image = ReadImage(path->second);
      for (std::size_t k = 0; k < m.points2d.size(); ++k) {
        if (m.point3d_ids[k].Valid()) samples.emplace_back(m.point3d_ids[k], Sample(image, m.points2d[k]));
      }
    } catch (const BadInput& e) {
      spdlog::warn("sfm: point colours: {}", e.what());
      samples.clear();
      const std::lock_guard lock(mutex);
      ++unreadable;
    }
    progress.Advance();
  });
  std::map<Point3DId, std::pair<Eigen::Vector3d, int>> sums;
  for (const auto& samples : samples_of) {
    for (const auto& [id, rgb] : samples) {
      auto entry = sums.try_emplace(id, Eigen::Vector3d::Zero(), 0).first;
      entry->second.first += rgb;
      ++entry->second.second;
    }
  }
  for (const auto& [id, entry] : sums) {
    const Eigen::Vector3d mean = entry.first / entry.second;
    for (int k = 0; k < 3; ++k) {
      model.points.at(id).rgb[k] = static_cast<std::uint8_t>(std::lround(255 * std::clamp(mean[k], 0.0, 1.0)));
    }
  }
  return unreadable;
}

}  // namespace benthic
