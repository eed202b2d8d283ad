#include "pm_pyramid.h"

#include <algorithm>
#include <cmath>

namespace benthic::pm {

Pinhole PinholeOf(const Camera& camera) {
  return {static_cast<float>(camera.Fx()), static_cast<float>(camera.Fy()),
          static_cast<float>(camera.Cx()), static_cast<float>(camera.Cy())};
}

GreyImage Downsample(const GreyImage& image) {
  GreyImage half;
  half.width = image.width / 2;
  half.height = image.height / 2;
  half.pixels.resize(static_cast<std::size_t>(half.width) * half.height);
  for (int y = 0; y < half.height; ++y) {
    const float* top = &image.pixels[static_cast<std::size_t>(2 * y) * image.width];
    const float* bottom = top + image.width;
    float* out = &half.pixels[static_cast<std::size_t>(y) * half.width];
    for (int x = 0; x < half.width; ++x) {
      out[x] = 0.25f * (top[2 * x] + top[2 * x + 1] + bottom[2 * x] + bottom[2 * x + 1]);
    }
  }
  return half;
}

Pinhole HalfCamera(const Pinhole& c) { return {c.fx / 2, c.fy / 2, c.cx / 2, c.cy / 2}; }

int LevelCount(const MvsView& reference, int levels, int min_size) {
  int count = 1;
  int w = reference.width, h = reference.height;
  while (count < levels && w / 2 >= min_size && h / 2 >= min_size) {
    w /= 2;
    h /= 2;
    ++count;
  }
  return count;
}

namespace {

LevelView FullView(const MvsView& view) {
  return {{view.width, view.height, view.grey}, PinholeOf(view.camera)};
}

LevelView HalfView(const LevelView& view) {
  return {Downsample(view.image), HalfCamera(view.camera)};
}

}  // namespace

std::vector<Level> BuildPyramid(const PatchMatchProblem& problem, int count) {
  std::vector<Level> pyramid(count);
  pyramid[0].reference = FullView(*problem.reference);
  for (const MvsView* source : problem.sources) pyramid[0].sources.push_back(FullView(*source));
  for (int l = 1; l < count; ++l) {
    const Level& finer = pyramid[l - 1];
    pyramid[l].reference = HalfView(finer.reference);
    for (const LevelView& source : finer.sources) pyramid[l].sources.push_back(HalfView(source));
  }
  return pyramid;
}

PlaneField UpsamplePlanes(const PlaneField& coarse, const Pinhole& coarse_camera, int width,
                          int height, const Pinhole& fine_camera, float depth_min,
                          float depth_max, float min_cos) {
  PlaneField fine(width, height);
  for (int y = 0; y < height; ++y) {
    const int cy = std::min(y / 2, coarse.height - 1);
    for (int x = 0; x < width; ++x) {
      const int cx = std::min(x / 2, coarse.width - 1);
      const std::size_t ci = static_cast<std::size_t>(cy) * coarse.width + cx;
      const Eigen::Vector3f point = coarse.depth[ci] * coarse_camera.Ray(cx, cy);
      Eigen::Vector3f normal = coarse.Normal(ci);
      const Eigen::Vector3f ray = fine_camera.Ray(x, y);
      float depth = PlaneDepthOnRay(point, normal, ray);
      if (!(depth >= depth_min && depth <= depth_max) || !Faces(normal, ray, min_cos)) {
        depth = coarse.depth[ci];
        normal = -ray.normalized();
      }
      fine.Set(static_cast<std::size_t>(y) * width + x, depth, normal, 0);
    }
  }
  return fine;
}

}  // namespace benthic::pm
