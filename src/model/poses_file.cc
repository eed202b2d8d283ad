// benthic-synth's gt/poses.txt (format in poses_file.h).
#include "benthic/model/poses_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/format_header.h"

namespace benthic {
namespace {

constexpr FileFormat kFormat{"# benthic-synth poses", kSynthPosesVersion,
                             "benthic-synth poses file", "poses file"};

// The first line: the magic and a version this benthic reads.
void ReadMagic(std::istream& in, const std::string& path) {
  std::string line;
  std::getline(in, line);
  CheckFormatLine(line, kFormat, path);
}

}  // namespace

void WriteSynthPoses(const std::vector<Rigid3d>& rig_from_world, const std::string& path) {
  std::ostringstream s;
  s << FormatLine(kFormat) << "\n"
    << "# One line per frame: FRAME QW QX QY QZ TX TY TZ\n"
    << "# rig_from_world: X_rig = R(q) * X_world + t, metres; the rig frame is the left camera.\n"
    << "# The right camera: right_from_left * rig_from_world (gt/true_calibration.yaml R, T).\n"
    << "# World: x along the survey, y across, z up.\n";
  char line[256];
  for (std::size_t i = 0; i < rig_from_world.size(); ++i) {
    const auto& q = rig_from_world[i].rotation;
    const auto& t = rig_from_world[i].translation;
    std::snprintf(line, sizeof(line), "%zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", i, q.w(),
                  q.x(), q.y(), q.z(), t.x(), t.y(), t.z());
    s << line;
  }
  WriteFileAtomic(path, s.str());
}

std::vector<Rigid3d> ReadSynthPoses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  ReadMagic(in, path);
  std::vector<Rigid3d> poses;
  std::string line;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + " line " + std::to_string(number);
    std::istringstream fields(line);
    long long frame;
    double qw, qx, qy, qz, tx, ty, tz;
    if (!(fields >> frame >> qw >> qx >> qy >> qz >> tx >> ty >> tz)) {
      throw BadInput(where + ": expected FRAME QW QX QY QZ TX TY TZ");
    }
    if (frame != static_cast<long long>(poses.size())) {
      throw BadInput(where + ": frame " + std::to_string(frame) + " where frame " +
                     std::to_string(poses.size()) + " was expected (frames are numbered from 0, "
                     "one line each, in order)");
    }
    poses.push_back({Eigen::Quaterniond(qw, qx, qy, qz).normalized(), Eigen::Vector3d(tx, ty, tz)});
  }
  return poses;
}

}  // namespace benthic
