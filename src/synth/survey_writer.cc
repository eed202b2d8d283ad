#include "survey_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"

namespace benthic {
namespace {

constexpr const char* kPosesMagic = "# benthic-synth poses 1";

}  // namespace

void WritePoses(const std::vector<Rigid3d>& poses, const std::string& path) {
  std::ostringstream s;
  s << kPosesMagic << "\n"
    << "# One line per frame: FRAME QW QX QY QZ TX TY TZ\n"
    << "# rig_from_world: X_rig = R(q) * X_world + t, metres; the rig frame is the left camera.\n"
    << "# The right camera: right_from_left * rig_from_world (gt/true_calibration.yaml R, T).\n"
    << "# World: x along the survey, y across, z up.\n";
  char line[256];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& q = poses[i].rotation;
    const auto& t = poses[i].translation;
    std::snprintf(line, sizeof(line), "%zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", i, q.w(),
                  q.x(), q.y(), q.z(), t.x(), t.y(), t.z());
    s << line;
  }
  WriteFileAtomic(path, s.str());
}

std::vector<Rigid3d> ReadPoses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot read the poses file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("# benthic-synth poses ", 0) != 0) {
    throw BadInput(path + ": not a benthic-synth poses file (no '" + std::string(kPosesMagic) +
                   "' first line)");
  }
  if (line != kPosesMagic) {
    throw BadInput(path + ": poses format '" + line.substr(22) + "' is newer than this benthic reads (1)");
  }
  std::vector<Rigid3d> poses;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::size_t frame;
    double qw, qx, qy, qz, tx, ty, tz;
    if (!(fields >> frame >> qw >> qx >> qy >> qz >> tx >> ty >> tz) || frame != poses.size()) {
      throw BadInput(path + ":" + std::to_string(number) + ": expected 'FRAME QW QX QY QZ TX TY TZ'");
    }
    poses.push_back({Eigen::Quaterniond(qw, qx, qy, qz).normalized(), Eigen::Vector3d(tx, ty, tz)});
  }
  return poses;
}

}  // namespace benthic
