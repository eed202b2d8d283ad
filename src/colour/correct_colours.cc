#include <tbb/parallel_for.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "benthic/colour/colour.h"
#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/progress.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/core/tool.h"
#include "benthic/image/image.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr const char* kStage = "colour";
constexpr const char* kVariant = "colour";

// Decodes an image that colour correction can use: RGB (or RGBA); throws BadInput otherwise.
Image ReadColourImage(const std::string& path, const ExpectedSize& size) {
  Image image = ReadImage(path, &size);
  if (image.Channels() < 3) {
    throw BadInput(path + ": a grey image (" + std::to_string(image.Channels()) +
                   " channel); colour correction needs RGB images");
  }
  return image;
}

// The images that could not be read, collected from worker threads.
class Problems {
 public:
  void Add(const ImageRow& image, const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    list_.emplace_back(image, message);
  }
  // Only once the threads are done.
  const std::vector<std::pair<ImageRow, std::string>>& List() const { return list_; }

 private:
  std::mutex mutex_;
  std::vector<std::pair<ImageRow, std::string>> list_;
};

// One ChannelStats per camera over all its images (--stats per-survey). Images that cannot be
// read are left out and reported in `unreadable` (image id -> message).
std::map<CameraId, ChannelStats> SurveyStats(const Project& project,
                                             const std::vector<ImageRow>& images,
                                             const std::map<ImageId, ExpectedSize>& sizes,
                                             const ColourOptions& o, ProgressSink& sink,
                                             std::map<ImageId, std::string>& unreadable) {
  std::map<CameraId, ChannelStats> stats;
  for (const auto& image : images) stats.try_emplace(image.camera_id);
  std::mutex mutex;
  Progress progress(sink, kStage, "survey statistics", images.size());
  tbb::parallel_for(std::size_t{0}, images.size(), [&](std::size_t i) {
    try {
      ChannelStats one;
      one.Add(ReadColourImage(project.ImagePath(images[i]), sizes.at(images[i].image_id)),
              o.statistics);
      std::lock_guard<std::mutex> lock(mutex);
      stats.at(images[i].camera_id).Merge(one);
    } catch (const BadInput& e) {
      std::lock_guard<std::mutex> lock(mutex);
      unreadable[images[i].image_id] = e.what();
    }
    progress.Advance();
  });
  return stats;
}

ColourTransform TransformFor(const ChannelStats& stats, const ColourOptions& o) {
  return o.method == "white-balance"
             ? WhiteBalanceTransform(stats, o.statistics)
             : GreyworldTransform(stats, o.statistics, o.target_mean, o.target_std);
}

}  // namespace

std::string ColourImagePath(const std::string& image_name) {
  return "images/colour/" + image_name;
}

std::string ColourInputsDigest(const Project& project) {
  Digest digest;
  for (const auto& image : project.Db().ReadImages()) digest.UpdateFileStamp(project.ImagePath(image));
  return digest.Hex();
}

namespace {

// The recorded copies that this run would write alike: present, and written by a run with the
// same options from the same originals (a killed run's finished copies count).
std::map<ImageId, std::string> DoneCopies(const Project& project, const RunInfo& run,
                                          const std::string& digest) {
  std::map<StageRunId, StageRunRow> runs;
  for (StageRunRow& row : project.Db().ReadStageRuns()) runs[row.run_id] = std::move(row);
  std::map<ImageId, std::string> done;
  int other = 0;
  for (const auto& v : project.Db().ReadImageVariants(kVariant)) {
    const auto by = runs.find(v.run_id);
    if (by != runs.end() && SameWork(by->second, run.options_json, digest, {})) {
      done[v.image_id] = v.path;
    } else {
      ++other;
    }
  }
  if (other > 0) {
    spdlog::info("colour: {} copy(ies) made with other options or from other originals: "
                 "correcting them again", other);
  }
  return done;
}

// The images still to correct: all with --force, else those without a done copy (a killed run
// leaves these). Counts the others in summary.skipped.
std::vector<ImageRow> ImagesToDo(const Project& project, const std::vector<ImageRow>& images,
                                 const std::map<ImageId, std::string>& done, bool force,
                                 ColourSummary& summary) {
  std::vector<ImageRow> todo;
  for (const auto& image : images) {
    const auto it = done.find(image.image_id);
    if (!force && it != done.end() && fs::exists(fs::path(project.Dir()) / it->second)) {
      ++summary.skipped;
    } else {
      todo.push_back(image);
    }
  }
  if (summary.skipped > 0) {
    spdlog::info("colour: {} image(s) already corrected (--force redoes them)", summary.skipped);
  }
  return todo;
}

// Reads, corrects and writes one image; returns its copy's path relative to the project.
// `survey` is the image's camera's statistics with --stats per-survey, else unused.
std::string CorrectOne(const Project& project, const ImageRow& row, const ExpectedSize& size,
                       const ColourOptions& o, const ChannelStats* survey) {
  Image image = ReadColourImage(project.ImagePath(row), size);
  ChannelStats own;
  if (o.stats == "per-image") own.Add(image, o.statistics);
  ApplyTransform(TransformFor(o.stats == "per-image" ? own : *survey, o), image);
  if (o.clahe) EqualiseLightness(image, o.clahe_clip, o.clahe_tiles);
  const std::string relative = ColourImagePath(row.name);
  const fs::path out = fs::path(project.Dir()) / relative;
  fs::create_directories(out.parent_path());
  WriteImage(out.string(), image);
  return relative;
}

// The images that could not be corrected: recorded with --skip-bad (then warnings), else one
// BadInput listing them all.
void ReportProblems(const Problems& problems, const ColourOptions& o, Database& db,
                    StageRunId run_id) {
  if (problems.List().empty()) return;
  if (!o.skip_bad) {
    std::string list;
    for (const auto& [image, message] : problems.List()) list += "\n  " + message;
    throw BadInput(std::to_string(problems.List().size()) + " image(s) cannot be corrected:" +
                   list + "\nthe others were corrected; pass --skip-bad to record these and go on");
  }
  for (const auto& [image, message] : problems.List()) {
    db.SetImageProblem({image.image_id, kStage, message, run_id});
    spdlog::warn("skipped: {}", message);
  }
}

}  // namespace

ColourSummary CorrectColours(const ColourOptions& o, const ToolContext& context) {
  Project project = Project::Open(context.common.project);
  Database& db = project.Db();
  const std::vector<ImageRow> images = db.ReadImages();
  if (images.empty()) {
    throw BadInput(context.common.project + ": the project has no images (was benthic-init run?)");
  }
  std::map<ImageId, std::string> originals;
  for (const ImageRow& image : images) originals[image.image_id] = project.ImagePath(image);
  CheckImagesFitTheirCameras(db, originals);
  const std::map<ImageId, ExpectedSize> sizes = CameraSizes(db);
  ColourSummary summary;
  const std::string digest = ColourInputsDigest(project);
  RecordStageRun(db, context.run, digest, [&](StageRunId run_id) {
    const std::map<ImageId, std::string> done = DoneCopies(project, context.run, digest);
    const std::vector<ImageRow> todo = ImagesToDo(project, images, done, context.common.force, summary);
    db.ClearImageProblems(kStage);

    // Per-survey statistics read every image; one already corrected that no longer reads is
    // only a warning, one still to do is a problem below.
    std::map<ImageId, std::string> unreadable;
    std::map<CameraId, ChannelStats> survey;
    if (o.stats == "per-survey") {
      survey = SurveyStats(project, images, sizes, o, context.progress, unreadable);
      for (const auto& [id, message] : unreadable) {
        if (done.count(id) && !context.common.force) spdlog::warn("{} (left out of the statistics)", message);
      }
    }
    Problems problems;
    std::mutex db_mutex;
    Progress progress(context.progress, kStage, "correct", todo.size());
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
      const ImageRow& row = todo[i];
      try {
        if (const auto bad = unreadable.find(row.image_id); bad != unreadable.end()) {
          throw BadInput(bad->second);
        }
        const auto stats = survey.find(row.camera_id);
        const std::string relative =
            CorrectOne(project, row, sizes.at(row.image_id), o,
                       stats != survey.end() ? &stats->second : nullptr);
        std::lock_guard<std::mutex> lock(db_mutex);
        db.SetImageVariant({row.image_id, kVariant, relative, run_id});
      } catch (const BadInput& e) {
        problems.Add(row, e.what());
      }
      progress.Advance();
    });
    progress.Finish();
    summary.bad = static_cast<int>(problems.List().size());
    summary.corrected = static_cast<int>(todo.size()) - summary.bad;
    ReportProblems(problems, o, db, run_id);
    return std::to_string(summary.corrected) + " corrected, " + std::to_string(summary.skipped) +
           " already done, " + std::to_string(summary.bad) + " bad";
  });
  return summary;
}

}  // namespace benthic
