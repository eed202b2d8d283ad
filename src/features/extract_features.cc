#include <tbb/parallel_for.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "benthic/core/digest.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/progress.h"
#include "benthic/core/project.h"
#include "benthic/core/stage_run.h"
#include "benthic/core/tool.h"
#include "benthic/features/features.h"
#include "benthic/image/image_probe.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

constexpr const char* kStage = "features";

// The file each image's features are computed from, by --images.
std::map<ImageId, std::string> SourcePaths(const Project& project,
                                           const std::vector<ImageRow>& images,
                                           const std::string& which) {
  std::map<ImageId, std::string> colour;
  if (which != "original") colour = project.VariantPaths("colour");
  std::map<ImageId, std::string> paths;
  for (const auto& image : images) {
    const auto it = colour.find(image.image_id);
    if (it != colour.end()) {
      paths[image.image_id] = it->second;
    } else if (which == "colour") {
      throw BadInput(project.Dir() + ": image " + image.name +
                     " has no colour-corrected copy (run benthic-colour, or pass --images auto)");
    } else {
      paths[image.image_id] = project.ImagePath(image);
    }
  }
  return paths;
}

// The images the features are found in: their paths, sizes and modification times.
std::string DigestOf(const std::map<ImageId, std::string>& paths) {
  Digest digest;
  for (const auto& [id, path] : paths) digest.UpdateFileStamp(path);
  return digest.Hex();
}

// The keypoints in the project count as done only when they were made with this run's options
// from the same images (a killed run's finished images do): otherwise they, and the matches made
// from them, are deleted, and every image is done again.
void KeepOnlyTheSameWork(Database& db, const RunInfo& run, const std::string& digest) {
  if (KeepsWork(db, kStage, run.options_json, digest, {})) return;
  Database::Transaction transaction(db);
  if (db.CountRows("keypoints") > 0) {
    spdlog::info("features: the options or the images differ from those of the features in the "
                 "project: extracting every image again (and deleting the matches made from "
                 "them: rerun benthic-match)");
    db.ClearFeatures();
  }
  StoreWork(db, kStage, run.options_json, digest, {});
  transaction.Commit();
}

template <typename T>
T Median(std::vector<T> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The features per image and the contrast thresholds that found them (they differ from image
// to image when the threshold adapts).
void LogCounts(const std::vector<int>& counts, const std::vector<double>& thresholds) {
  if (counts.empty()) return;
  const auto [low, high] = std::minmax_element(thresholds.begin(), thresholds.end());
  spdlog::info("features: {} per image (median; fewest {}, most {}), contrast threshold {:.4g} "
               "(median; {:.4g} to {:.4g})",
               Median(counts), *std::min_element(counts.begin(), counts.end()),
               *std::max_element(counts.begin(), counts.end()), Median(thresholds), *low, *high);
}

}  // namespace

FeaturesSummary ExtractFeatures(const FeaturesOptions& o, const ToolContext& context) {
  Project project = Project::Open(context.common.project);
  Database& db = project.Db();
  const std::vector<ImageRow> images = db.ReadImages();
  if (images.empty()) {
    throw BadInput(context.common.project + ": the project has no images (was benthic-init run?)");
  }
  const std::map<ImageId, std::string> paths = SourcePaths(project, images, o.images);
  CheckImagesFitTheirCameras(db, paths);
  const std::map<ImageId, ExpectedSize> sizes = CameraSizes(db);
  const std::string digest = DigestOf(paths);
  FeaturesSummary summary;
  RecordStageRun(db, context.run, digest, [&](StageRunId) {
    KeepOnlyTheSameWork(db, context.run, digest);
    std::vector<ImageRow> todo;
    const std::vector<ImageId> done_ids = db.ReadKeypointImageIds();
    const std::set<ImageId> done(done_ids.begin(), done_ids.end());
    for (const auto& image : images) {
      if (!context.common.force && done.count(image.image_id)) {
        ++summary.skipped;
      } else {
        todo.push_back(image);
      }
    }
    if (summary.skipped > 0) {
      spdlog::info("features: {} image(s) already have features (--force redoes them)",
                   summary.skipped);
    }
    std::mutex mutex;
    std::vector<std::string> problems;
    std::vector<int> counts;
    std::vector<double> thresholds;
    Progress progress(context.progress, kStage, "extract", todo.size());
    tbb::parallel_for(std::size_t{0}, todo.size(), std::size_t{1}, [&](std::size_t i) {
      const ImageRow& image = todo[i];
      const std::string& path = paths.at(image.image_id);
      try {
        const FeatureSet features = ExtractSift(ReadGrey8(path, &sizes.at(image.image_id)), o.sift);
        std::lock_guard<std::mutex> lock(mutex);
        Database::Transaction transaction(db);
        db.WriteKeypoints(image.image_id, features.keypoints);
        db.WriteDescriptors(image.image_id, features.descriptors);
        transaction.Commit();
        summary.features += features.keypoints.rows;
        ++summary.extracted;
        counts.push_back(features.keypoints.rows);
        thresholds.push_back(features.contrast_threshold);
        if (features.keypoints.rows == 0) {
          ++summary.featureless;
          spdlog::warn("{}: no features found (an image without texture?)", path);
        }
      } catch (const BadInput& e) {
        std::lock_guard<std::mutex> lock(mutex);
        problems.push_back(e.what());
      }
      progress.Advance();
    });
    progress.Finish();
    LogCounts(counts, thresholds);
    if (!problems.empty()) {
      std::string list;
      for (const auto& p : problems) list += "\n  " + p;
      throw BadInput(std::to_string(problems.size()) + " image(s) cannot be read:" + list +
                     "\nthe others have their features; a rerun does only the missing ones");
    }
    return std::to_string(summary.extracted) + " images, " + std::to_string(summary.features) +
           " features, " + std::to_string(summary.skipped) + " already done";
  });
  return summary;
}

std::string FeaturesInputsDigest(const FeaturesOptions& o, const Project& project) {
  return DigestOf(SourcePaths(project, project.Db().ReadImages(), o.images));
}

}  // namespace benthic
