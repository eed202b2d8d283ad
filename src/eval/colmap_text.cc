// COLMAP's text sparse model as benthic-eval sees it: the points of points3D.txt (with their
// colours) and the poses of images.txt, each file read alone by the model module.
#include "benthic/eval/model.h"
#include "benthic/eval/poses.h"
#include "benthic/model/colmap_model.h"

namespace benthic {

Model ReadColmapPoints(const std::string& path) {
  Model model;
  model.path = path;
  for (const ColmapTextPoint& record : ReadColmapPointsText(path)) {
    const std::array<std::uint8_t, 3>& rgb = record.point.rgb;
    model.vertices.push_back(record.point.xyz);
    model.colours.emplace_back(rgb[0] / 255.f, rgb[1] / 255.f, rgb[2] / 255.f);
  }
  return model;
}

std::vector<NamedPose> ReadColmapImages(const std::string& path) {
  std::vector<NamedPose> poses;
  for (ColmapTextImage& record : ReadColmapImagesText(path, ColmapPoints2D::kSkip)) {
    poses.push_back({std::move(record.image.name), record.image.cam_from_world});
  }
  return poses;
}

}  // namespace benthic
