#include "survey_writer.h"

// OpenMesh's IO header must come before the mesh types.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"

namespace benthic {
namespace {

struct MeshTraits : OpenMesh::DefaultTraits {
  VertexAttributes(OpenMesh::Attributes::Color);
  using Color = OpenMesh::Vec3uc;
};
using PlyMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

constexpr const char* kPosesMagic = "# benthic-synth poses 1";

}  // namespace

void WriteGroundTruthMesh(const TriangleMesh& mesh, const std::string& path) {
  PlyMesh out;
  std::vector<PlyMesh::VertexHandle> handles;
  handles.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const auto h = out.add_vertex(PlyMesh::Point(v.x(), v.y(), v.z()));
    const auto& a = mesh.albedo[i];
    const auto byte = [](float x) {
      return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
    };
    out.set_color(h, PlyMesh::Color(byte(a.x()), byte(a.y()), byte(a.z())));
    handles.push_back(h);
  }
  for (const auto& t : mesh.triangles) out.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
  const std::string temporary = TemporaryPathFor(path);
  const OpenMesh::IO::Options options =
      OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::LSB | OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::write_mesh(out, temporary, options)) {
    throw BadInput(path + ": cannot write the mesh");
  }
  CommitTemporary(temporary, path);
}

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
