// COLMAP's text sparse model: points3D.txt (points and colours) and images.txt (poses).
#include <fstream>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/eval/model.h"
#include "benthic/eval/poses.h"

namespace benthic {

Model ReadColmapPoints(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  Model model;
  model.path = path;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    long long id;
    double x, y, z;
    int r, g, b;
    if (!(words >> id >> x >> y >> z >> r >> g >> b)) {
      throw BadInput(path + " line " + std::to_string(number) +
                     ": expected POINT3D_ID X Y Z R G B ERROR TRACK[]");
    }
    model.vertices.emplace_back(x, y, z);
    model.colours.emplace_back(r / 255.f, g / 255.f, b / 255.f);
  }
  return model;
}

// images.txt: two lines per image, "IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME" then the
// 2D points (skipped).
std::vector<NamedPose> ReadColmapImages(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  std::vector<NamedPose> poses;
  std::string line;
  std::size_t number = 0;
  bool points_line = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') {
      if (points_line && line.empty()) points_line = false;  // an image without 2D points
      continue;
    }
    if (points_line) {
      points_line = false;
      continue;
    }
    std::istringstream words(line);
    long long id, camera;
    double qw, qx, qy, qz, tx, ty, tz;
    NamedPose pose;
    if (!(words >> id >> qw >> qx >> qy >> qz >> tx >> ty >> tz >> camera >> pose.name)) {
      throw BadInput(path + " line " + std::to_string(number) +
                     ": expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME");
    }
    pose.cam_from_world = Rigid3d(Eigen::Quaterniond(qw, qx, qy, qz).normalized(), {tx, ty, tz});
    poses.push_back(pose);
    points_line = true;
  }
  return poses;
}

}  // namespace benthic
