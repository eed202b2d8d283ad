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
#include "benthic/init/default_camera.h"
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

// A mono project without a calibration: one camera per image size and guessed focal length
// (init/default_camera.h: EXIF's when the header gives one, else 1.2 x the larger side).
std::vector<GuessedCamera> GuessMonoCameras(std::vector<InputImage>& images) {
  std::vector<GuessedCamera> cameras;
  for (auto& image : images) {
    const GuessedCamera guess = GuessCamera(image.info);
    auto it = std::find_if(cameras.begin(), cameras.end(), [&](const GuessedCamera& c) {
      return c.camera.width == guess.camera.width && c.camera.height == guess.camera.height &&
             c.camera.params == guess.camera.params;
    });
    if (it == cameras.end()) {
      spdlog::info("no calibration: camera {} ({}x{}) guessed with f = {:.1f} px ({}), the "
                   "principal point at the centre and no distortion; benthic-sfm refines it",
                   cameras.size() + 1, guess.camera.width, guess.camera.height,
                   guess.camera.Fx(), guess.source == IntrinsicsSource::kExif
                                          ? "from EXIF" : "1.2 x the larger side");
      cameras.push_back(guess);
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

// COLMAP's text model (images.txt, which benthic-sfm writes) separates its fields by spaces, so
// an image name (relative to the image root) cannot hold white space: refused here, before the
// pipeline runs, rather than by benthic-sfm at the end of it.
void CheckNamesHaveNoSpaces(const std::vector<InputImage>& images, const std::string& root) {
  std::vector<std::string> spaced;
  for (const InputImage& image : images) {
    const std::string name = RelativeName(image.path, root);
    if (name.find_first_of(" \t\n\r") != std::string::npos) spaced.push_back(image.path);
  }
  if (spaced.empty()) return;
  throw BadInput(std::to_string(spaced.size()) + " image name(s) hold white space, which "
                 "COLMAP's text model (sparse/images.txt) cannot hold:" + ListForMessage(spaced) +
                 "\nrename them (e.g. spaces to '_'); the folder above them, " + root +
                 ", may keep its spaces");
}

// What the stages wrote from the project's previous database: stale once a new one replaces it
// (benthic-init --force), so removed with it; so is eval/ when benthic-run wrote it (its key is
// there). logs/ stays: benthic-run is writing this run's init.log there, and the logs are the
// project's history.
void RemoveStageOutputs(const std::string& dir) {
  for (const char* folder :
       {"images/colour", "sparse", "dense", "mesh", "texture", "report", "eval"}) {
    const fs::path path = fs::path(dir) / folder;
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    if (path.filename() == "eval" && !fs::exists(path / "benthic-run.key", ec)) continue;
    fs::remove_all(path);
    spdlog::info("removed {}: it belonged to the project this one replaces", path.string());
  }
  std::error_code ec;
  if (fs::is_empty(fs::path(dir) / "images", ec)) fs::remove(fs::path(dir) / "images", ec);
}

std::string InputsDigest(const std::vector<std::string>& calibration,
                         const std::vector<InputImage>& images) {
  Digest digest;
  for (const auto& file : calibration) digest.UpdateFile(file);
  for (const auto& image : images) digest.UpdateFileStamp(image.path);
  return digest.Hex();
}

// The images of a survey in their frames.
struct Survey {
  std::vector<InputImage> images;  // stereo: left and right of each frame in turn
  std::vector<ImagePair> pairs;    // one per frame
  std::vector<std::string> dropped;  // unpaired images left out (--drop-unpaired)
};

// Steps 1-2: list and pair.
Survey ListAndPair(const InitOptions& options) {
  Survey survey;
  if (options.images.empty()) {
    Pairing pairing = PairImages(ListImages(options.left, "--left"),
                                 ListImages(options.right, "--right"), options.pair_regex);
    if (!pairing.unpaired.empty() && !options.drop_unpaired) {
      throw BadInput(std::to_string(pairing.unpaired.size()) +
                     " image(s) have no partner (pairing key: group 1 of --pair-regex '" +
                     options.pair_regex + "'):" + ListForMessage(pairing.unpaired) +
                     "\npass --drop-unpaired to continue without them");
    }
    survey.dropped = pairing.unpaired;
    if (pairing.pairs.empty()) throw BadInput("no left/right pairs: nothing to put in a project");
    survey.pairs = std::move(pairing.pairs);
    for (const auto& p : survey.pairs) {
      survey.images.push_back({p.left, 0, {}});
      survey.images.push_back({p.right, 1, {}});
    }
    return survey;
  }
  for (const auto& path : ListImages(options.images, "--images")) {
    std::string key = PairKey(path, options.pair_regex);
    if (key.empty()) key = fs::path(path).stem().string();
    survey.pairs.push_back({key, path, ""});
    survey.images.push_back({path, 0, {}});
  }
  return survey;
}

// Step 3: the cameras of the calibration (none for a mono survey without one) and the rig.
struct Cameras {
  std::vector<Camera> cameras;
  std::vector<IntrinsicsSource> sources;  // where each camera's intrinsics came from
  std::optional<StereoRig> rig;
};

// `first` is the survey's first image: a calibration without an image size (OpenCV's
// stereoCalibrate writes none) takes its size, which step 4 then checks on every image.
Cameras ReadCameras(const InitOptions& options, const InputImage& first, const std::string& root) {
  Cameras result;
  if (options.images.empty() || !options.calibration.empty()) {
    std::optional<ImageSizeFallback> size;
    try {
      const ImageInfo info = ProbeImage(first.path);
      size = ImageSizeFallback{info.width, info.height, RelativeName(first.path, root)};
    } catch (const BadInput&) {
      // an unreadable image is reported with all the others in step 4
    }
    if (options.images.empty()) {
      result.rig = ReadStereoCalibration(options.calibration, options.translation_unit, size);
      result.cameras = {result.rig->left, result.rig->right};
    } else {
      result.cameras = {ReadCameraCalibration(options.calibration, size)};
    }
    result.sources.assign(result.cameras.size(), IntrinsicsSource::kCalibration);
  }
  return result;
}

// Step 5: the new database, put in place when complete.
void WriteProject(const InitOptions& options, const ToolContext& context, const Survey& survey,
                  const Cameras& calibration, const InitSummary& summary) {
  const std::string& dir = context.common.project;
  const std::vector<InputImage>& images = survey.images;
  const std::vector<ImagePair>& pairs = survey.pairs;
  const bool stereo = calibration.rig.has_value();
  fs::create_directories(dir);
  PendingDatabase pending(dir);
  Database& db = pending.Db();
  Database::Transaction transaction(db);
  db.SetMeta("mode", summary.mode);
  db.SetMeta("image_root", summary.image_root);
  std::vector<CameraId> camera_ids;
  for (std::size_t c = 0; c < calibration.cameras.size(); ++c) {
    // COLMAP's meaning: 1 when the focal length comes from a calibration or EXIF, 0 for its guess.
    CameraRow row = ToCameraRow(calibration.cameras[c]);
    row.prior_focal_length = calibration.sources[c] != IntrinsicsSource::kDefault;
    camera_ids.push_back(db.AddCamera(row));
    SetIntrinsicsSource(db, camera_ids.back(), calibration.sources[c]);
  }
  RigId rig_id;
  if (const auto& rig = calibration.rig) {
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
}

}  // namespace

std::string InitInputsDigest(const InitOptions& options) {
  return InputsDigest(options.calibration, ListAndPair(options).images);
}

InitSummary CreateProject(const InitOptions& options, const ToolContext& context) {
  const std::string& dir = context.common.project;
  CheckExistingProject(dir, context.common.force);
  CheckDirectoryCanBeWritten(dir);
  InitSummary summary;
  summary.mode = options.images.empty() ? "stereo" : "mono";
  Survey survey = ListAndPair(options);
  if (!survey.dropped.empty()) {
    spdlog::warn("leaving out {} unpaired image(s):{}", survey.dropped.size(),
                 ListForMessage(survey.dropped));
    summary.dropped = survey.dropped;
  }
  std::vector<std::string> paths;
  for (const auto& image : survey.images) paths.push_back(image.path);
  summary.image_root = CommonRoot(paths);
  CheckNamesHaveNoSpaces(survey.images, summary.image_root);
  Cameras calibration = ReadCameras(options, survey.images.front(), summary.image_root);
  if (calibration.rig) summary.baseline_m = calibration.rig->BaselineM();
  // Step 4: probe; a mono survey without a calibration gets a camera per image size.
  ProbeImages(survey.images, options.verify == "full" ? VerifyLevel::kFull : VerifyLevel::kHeader,
              context.progress);
  if (calibration.cameras.empty()) {
    for (const GuessedCamera& guess : GuessMonoCameras(survey.images)) {
      calibration.cameras.push_back(guess.camera);
      calibration.sources.push_back(guess.source);
    }
  } else {
    CheckSizes(survey.images, calibration.cameras,
               options.calibration.empty() ? "" : options.calibration.front());
  }
  summary.frames = static_cast<int>(survey.pairs.size());
  summary.images = static_cast<int>(survey.images.size());
  const bool replacing = ProjectExists(dir);
  WriteProject(options, context, survey, calibration, summary);
  if (replacing) RemoveStageOutputs(dir);
  return summary;
}

}  // namespace benthic
