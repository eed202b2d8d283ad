// benthic's rig.txt (format in rig_file.h).
#include "benthic/model/rig_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/format_header.h"
#include "colmap_common.h"

namespace benthic {
namespace {

constexpr FileFormat kFormat{"benthic-rig", kRigFileVersion, "benthic rig file", "rig file"};
// How far a frame's image poses may be from the rig's: radians, and metres (relative beyond
// 1 m, so that a survey kilometres from its origin is held to the same number of digits).
constexpr double kPoseTolerance = 1e-6;


void AppendPose(std::ostream& out, const Rigid3d& pose) {
  const Eigen::Quaterniond& q = pose.rotation;
  const Eigen::Vector3d& t = pose.translation;
  out << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << t.x() << ' ' << t.y()
      << ' ' << t.z();
}

[[noreturn]] void Fail(const std::string& where, const std::string& what) {
  throw BadInput(where + ": " + what);
}

// The words of one line; Fail() names the file and line.
struct Line {
  std::istringstream words;
  std::string where;

  [[noreturn]] void Fail(const std::string& what) const { benthic::Fail(where, what); }
  template <typename IdType>
  IdType ReadId(const char* name) {
    std::int64_t value = -1;
    if (!(words >> value) || value < 0) Fail(std::string("expected ") + name + " (an id)");
    return IdType(value);
  }
  Rigid3d ReadPose() {
    double v[7];
    for (double& value : v) {
      if (!(words >> value)) Fail("expected QW QX QY QZ TX TY TZ (7 numbers)");
    }
    Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
    const double norm = q.norm();
    if (norm == 0) Fail("the quaternion QW QX QY QZ is zero");
    if (std::abs(norm - 1) > 1e-14) q.coeffs() /= norm;  // as colmap_model.h's PoseFromColmap
    return {q, Eigen::Vector3d(v[4], v[5], v[6])};
  }
  void ExpectEnd() {
    std::string extra;
    if (words >> extra) Fail("unexpected '" + extra + "' after the last field");
  }
};

void ReadMagic(std::istream& in, const std::string& path) {
  std::string line;
  std::getline(in, line);
  CheckFormatLine(line, kFormat, path);
}

ModelRig ReadRig(Line& line) {
  ModelRig rig;
  rig.rig_id = line.ReadId<RigId>("RIG_ID");
  rig.left_camera_id = line.ReadId<CameraId>("LEFT_CAMERA_ID");
  rig.right_camera_id = line.ReadId<CameraId>("RIGHT_CAMERA_ID");
  rig.right_from_left = line.ReadPose();
  line.ExpectEnd();
  return rig;
}

ModelFrame ReadFrame(Line& line) {
  ModelFrame frame;
  frame.frame_id = line.ReadId<FrameId>("FRAME_ID");
  frame.rig_id = line.ReadId<RigId>("RIG_ID");
  frame.left_image_id = line.ReadId<ImageId>("LEFT_IMAGE_ID");
  frame.right_image_id = line.ReadId<ImageId>("RIGHT_IMAGE_ID");
  frame.rig_from_world = line.ReadPose();
  line.ExpectEnd();
  return frame;
}

// "" when the poses agree, else how far apart they are.
std::string PoseDifference(const Rigid3d& a, const Rigid3d& b) {
  const double angle = a.rotation.angularDistance(b.rotation);
  const double distance = (a.translation - b.translation).norm();
  const double scale = std::max(1.0, b.translation.norm());
  if (angle <= kPoseTolerance && distance <= kPoseTolerance * scale) return "";
  std::ostringstream out;
  out << "by " << angle << " rad in rotation and " << distance << " in translation";
  return out.str();
}

const ModelImage& FrameImage(const std::string& where, const Reconstruction& model, ImageId id,
                             CameraId rig_camera, const std::string& role) {
  const auto image = model.images.find(id);
  if (image == model.images.end()) {
    Fail(where, "the " + role + " image " + IdText(id) + " is not in the model (images.txt)");
  }
  if (image->second.camera_id != rig_camera) {
    Fail(where, "the " + role + " image " + IdText(id) + " uses camera " +
                    IdText(image->second.camera_id) + ", but the rig's " + role + " camera is " +
                    IdText(rig_camera));
  }
  return image->second;
}

void CheckFrame(const std::string& where, const ModelFrame& frame,
                const std::map<RigId, ModelRig>& rigs, const Reconstruction& model) {
  const auto rig = rigs.find(frame.rig_id);
  if (rig == rigs.end()) {
    Fail(where, "frame " + IdText(frame.frame_id) + " refers to rig " + IdText(frame.rig_id) +
                    ", which is not in the file");
  }
  const ModelImage& left =
      FrameImage(where, model, frame.left_image_id, rig->second.left_camera_id, "left");
  const ModelImage& right =
      FrameImage(where, model, frame.right_image_id, rig->second.right_camera_id, "right");
  const std::string left_off = PoseDifference(left.cam_from_world, frame.rig_from_world);
  if (!left_off.empty()) {
    Fail(where, "frame " + IdText(frame.frame_id) + ": the left image's cam_from_world differs " +
                    "from the frame's rig_from_world " + left_off);
  }
  const std::string right_off =
      PoseDifference(right.cam_from_world, rig->second.right_from_left * frame.rig_from_world);
  if (!right_off.empty()) {
    Fail(where, "frame " + IdText(frame.frame_id) + ": the right image's cam_from_world differs " +
                    "from right_from_left * rig_from_world " + right_off);
  }
}

}  // namespace

void WriteRigFile(const std::string& path, const Reconstruction& model) {
  std::ostringstream out;
  out.precision(17);
  out << FormatLine(kFormat) << '\n'
      << "# RIG RIG_ID LEFT_CAMERA_ID RIGHT_CAMERA_ID QW QX QY QZ TX TY TZ   (right_from_left)\n"
      << "# FRAME FRAME_ID RIG_ID LEFT_IMAGE_ID RIGHT_IMAGE_ID QW QX QY QZ TX TY TZ   "
         "(rig_from_world)\n";
  for (const auto& [id, rig] : model.rigs) {
    out << "RIG " << id << ' ' << rig.left_camera_id << ' ' << rig.right_camera_id << ' ';
    AppendPose(out, rig.right_from_left);
    out << '\n';
  }
  for (const auto& [id, frame] : model.frames) {
    out << "FRAME " << id << ' ' << frame.rig_id << ' ' << frame.left_image_id << ' '
        << frame.right_image_id << ' ';
    AppendPose(out, frame.rig_from_world);
    out << '\n';
  }
  WriteFileAtomic(path, out.str());
}

void ReadRigFile(const std::string& path, Reconstruction& model) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot be read");
  ReadMagic(in, path);
  std::map<RigId, ModelRig> rigs;
  std::map<FrameId, ModelFrame> frames;
  std::vector<std::pair<FrameId, std::string>> frame_lines;  // checked once every rig is known
  std::string text;
  for (std::size_t number = 2; std::getline(in, text); ++number) {
    Line line{std::istringstream(text), path + " line " + std::to_string(number)};
    std::string tag;
    if (!(line.words >> tag) || tag[0] == '#') continue;
    if (tag == "RIG") {
      const ModelRig rig = ReadRig(line);
      if (!rigs.emplace(rig.rig_id, rig).second) line.Fail("rig " + IdText(rig.rig_id) + " repeated");
    } else if (tag == "FRAME") {
      const ModelFrame frame = ReadFrame(line);
      if (!frames.emplace(frame.frame_id, frame).second) {
        line.Fail("frame " + IdText(frame.frame_id) + " repeated");
      }
      frame_lines.emplace_back(frame.frame_id, line.where);
    } else {
      line.Fail("unknown record '" + tag + "', expected RIG or FRAME");
    }
  }
  for (const auto& [id, where] : frame_lines) {
    CheckFrame(where, frames.at(id), rigs, model);
  }
  model.rigs = std::move(rigs);
  model.frames = std::move(frames);
}

void WriteOrRemoveRigFile(const std::string& model_dir, const Reconstruction& model) {
  Ensure(model.frames.empty() || !model.rigs.empty(), "a model with frames but no rigs");
  const std::string path = model_dir + "/rig.txt";
  if (!model.rigs.empty()) {
    WriteRigFile(path, model);
    return;
  }
  std::error_code error;
  std::filesystem::remove(path, error);
  if (error) throw BadInput(path + ": cannot remove this stale rig file: " + error.message());
}

}  // namespace benthic
