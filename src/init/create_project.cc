#include <tbb/parallel_for.h>

#include <filesystem>
#include <mutex>
#include <optional>

#include "benthic/camera/calibration.h"
#include "benthic/core/atomic_file.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/progress.h"
#include "benthic/core/project.h"
#include "benthic/image/image_probe.h"
#include "benthic/init/image_list.h"
#include "benthic/init/init.h"
#include "benthic/init/pairing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr std::size_t kListedInMessages = 20;

std::string ListForMessage(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < kListedInMessages; ++i) out += "\n  " + items[i];
  if (items.size() > kListedInMessages) {
    out += "\n  ... and " + std::to_string(items.size() - kListedInMessages) + " more";
  }
  return out;
}

// The images of one project, each with the camera it belongs to (0 left/mono, 1 right).
struct InputImage {
  std::string path;
  int camera = 0;
  ImageInfo info;
};

// Step 4: every header (or image) read in parallel; all problems reported together.
void ProbeImages(std::vector<InputImage>& images, VerifyLevel level, ProgressSink& sink) {
  Progress progress(sink, "init", level == VerifyLevel::kFull ? "decode images" : "read headers",
                    images.size());
  std::mutex mutex;
  std::vector<std::string> problems;
  tbb::parallel_for(std::size_t{0}, images.size(), [&](std::size_t i) {
    try {
      images[i].info = ProbeImage(images[i].path, level);
    } catch (const BadInput& e) {
      std::lock_guard<std::mutex> lock(mutex);
      problems.push_back(e.what());
    }
    progress.Advance();
  });
  progress.Finish();
  if (!problems.empty()) {
    std::sort(problems.begin(), problems.end());
    throw BadInput(std::to_string(problems.size()) + " image(s) cannot be read:" +
                   ListForMessage(problems));
  }
}

void CheckSizes(const std::vector<InputImage>& images, const std::vector<Camera>& cameras,
                const std::string& calibration) {
  std::vector<std::string> wrong;
  for (const auto& image : images) {
    const Camera& cam = cameras[image.camera];
    if (image.info.width != cam.width || image.info.height != cam.height) {
      wrong.push_back(image.path + " is " + std::to_string(image.info.width) + "x" +
                      std::to_string(image.info.height));
    }
  }
  if (!wrong.empty()) {
    throw BadInput(std::to_string(wrong.size()) + " image(s) differ in size from the calibration " +
                   calibration + " (" + std::to_string(cameras[0].width) + "x" +
                   std::to_string(cameras[0].height) + "):" + ListForMessage(wrong));
  }
}

// A mono project without a calibration: one camera per image size, with COLMAP's initial
// guess for the focal length (1.2 x the larger side) marked as not a prior.
std::vector<Camera> GuessMonoCameras(std::vector<InputImage>& images) {
  std::vector<Camera> cameras;
  for (auto& image : images) {
    auto it = std::find_if(cameras.begin(), cameras.end(), [&](const Camera& c) {
      return c.width == image.info.width && c.height == image.info.height;
    });
    if (it == cameras.end()) {
      const double f = 1.2 * std::max(image.info.width, image.info.height);
      Eigen::Matrix3d K;
      K << f, 0, image.info.width / 2.0 - kColmapPixelOffset, 0, f,
          image.info.height / 2.0 - kColmapPixelOffset, 0, 0, 1;
      cameras.push_back(CameraFromOpenCv(K, {}, image.info.width, image.info.height));
      it = cameras.end() - 1;
    }
    image.camera = static_cast<int>(it - cameras.begin());
  }
  return cameras;
}

// Refuses to replace a project unless --force, and never one a newer benthic wrote.
void CheckExistingProject(const std::string& dir, bool force) {
  if (!ProjectExists(dir)) return;
  const std::string db_path = DatabasePathOf(dir);
  std::optional<int> version;
  try {
    version = Database::PeekFormatVersion(db_path);
  } catch (const BadInput&) {
    // Not a database we can read: --force may replace it.
  }
  if (version && *version > kDatabaseFormatVersion) {
    throw BadInput(db_path + ": written by a newer benthic (project format version " +
                   std::to_string(*version) + ", this one writes " +
                   std::to_string(kDatabaseFormatVersion) +
                   "); it is left untouched: use the newer benthic, or remove it yourself");
  }
  if (!force) {
    throw BadInput(dir + ": a project already exists there (" + db_path +
                   "); pass --force to replace it with a new one");
  }
}

std::string InputsDigest(const std::vector<std::string>& calibration,
                         const std::vector<InputImage>& images) {
  Digest digest;
  for (const auto& file : calibration) digest.UpdateFile(file);
  for (const auto& image : images) digest.UpdateFileStamp(image.path);
  return digest.Hex();
}

}  // namespace

InitSummary CreateProject(const InitOptions& options, const ToolContext& context) {
  const std::string& dir = context.common.project;
  CheckExistingProject(dir, context.common.force);
  CheckDirectoryCanBeWritten(dir);
  const bool stereo = options.images.empty();
  const VerifyLevel level = options.verify == "full" ? VerifyLevel::kFull : VerifyLevel::kHeader;
  InitSummary summary;
  summary.mode = stereo ? "stereo" : "mono";

  // 1-2. List and pair.
  std::vector<InputImage> images;
  std::vector<ImagePair> pairs;
  if (stereo) {
    Pairing pairing = PairImages(ListImages(options.left, "--left"),
                                 ListImages(options.right, "--right"), options.pair_regex);
    if (!pairing.unpaired.empty()) {
      if (!options.drop_unpaired) {
        throw BadInput(std::to_string(pairing.unpaired.size()) +
                       " image(s) have no partner (pairing key: group 1 of --pair-regex '" +
                       options.pair_regex + "'):" + ListForMessage(pairing.unpaired) +
                       "\npass --drop-unpaired to continue without them");
      }
      spdlog::warn("leaving out {} unpaired image(s):{}", pairing.unpaired.size(),
                   ListForMessage(pairing.unpaired));
      summary.dropped = pairing.unpaired;
    }
    if (pairing.pairs.empty()) throw BadInput("no left/right pairs: nothing to put in a project");
    pairs = std::move(pairing.pairs);
    for (const auto& p : pairs) {
      images.push_back({p.left, 0, {}});
      images.push_back({p.right, 1, {}});
    }
  } else {
    for (const auto& path : ListImages(options.images, "--images")) {
      std::string key = PairKey(path, options.pair_regex);
      if (key.empty()) key = fs::path(path).stem().string();
      pairs.push_back({key, path, ""});
      images.push_back({path, 0, {}});
    }
  }

  // 3. Calibration.
  std::vector<Camera> cameras;
  std::optional<StereoRig> rig;
  const std::string calibration_text =
      options.calibration.empty() ? "" : options.calibration.front();
  if (stereo) {
    rig = ReadStereoCalibration(options.calibration, options.translation_unit);
    cameras = {rig->left, rig->right};
    summary.baseline_m = rig->BaselineM();
  } else if (!options.calibration.empty()) {
    cameras = {ReadCameraCalibration(options.calibration)};
  }

  // 4. Probe.
  ProbeImages(images, level, context.progress);
  if (cameras.empty()) {
    cameras = GuessMonoCameras(images);
  } else {
    CheckSizes(images, cameras, calibration_text);
  }

  // 5. Write.
  std::vector<std::string> paths;
  for (const auto& image : images) paths.push_back(image.path);
  summary.image_root = CommonRoot(paths);
  summary.frames = static_cast<int>(pairs.size());
  summary.images = static_cast<int>(images.size());

  fs::create_directories(dir);
  PendingDatabase pending(dir);
  Database& db = pending.Db();
  Database::Transaction transaction(db);
  db.SetMeta("mode", summary.mode);
  db.SetMeta("image_root", summary.image_root);
  std::vector<CameraId> camera_ids;
  for (auto& camera : cameras) {
    CameraRow row = ToCameraRow(camera);
    row.prior_focal_length = stereo || !options.calibration.empty();
    camera_ids.push_back(db.AddCamera(row));
  }
  RigId rig_id;
  if (rig) {
    rig_id = db.AddRig({RigId(), "stereo", rig->BaselineM()});
    db.AddRigCamera(ToRigCameraRow(rig_id, camera_ids[0], "left", Rigid3d()));
    db.AddRigCamera(ToRigCameraRow(rig_id, camera_ids[1], "right", rig->right_from_left));
  }
  Progress progress(context.progress, "init", "write database", pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    FrameRow frame;
    frame.name = pairs[i].key;
    frame.rig_id = rig_id;
    const InputImage& left = images[stereo ? 2 * i : i];
    frame.left_image_id = db.AddImage(
        {ImageId(), RelativeName(left.path, summary.image_root), camera_ids[left.camera]});
    if (stereo) {
      const InputImage& right = images[2 * i + 1];
      frame.right_image_id = db.AddImage(
          {ImageId(), RelativeName(right.path, summary.image_root), camera_ids[right.camera]});
    }
    db.AddFrame(frame);
    progress.Advance();
  }
  progress.Finish();
  const std::string message = std::to_string(summary.frames) + " frames, " +
                              std::to_string(summary.images) + " images";
  db.BeginStageRun(CompletedStageRun(context.run, InputsDigest(options.calibration, images),
                                     message));
  transaction.Commit();
  pending.Commit();
  return summary;
}

}  // namespace benthic
