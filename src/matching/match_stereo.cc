// Step 2 of benthic-match: left-right matching of each stereo frame (see matching/matching.h).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <set>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/matching/band_estimate.h"
#include "benthic/matching/descriptor_distance.h"
#include "benthic/matching/rectified_keypoints.h"
#include "match_steps.h"

namespace benthic {
namespace {

constexpr std::size_t kBlock = 32;         // frames per transaction
constexpr std::size_t kDepthSample = 12;   // frames of the first pass
// A frame whose filters drop more than this share of at least kFewCandidates candidates says
// which filter took them.
constexpr double kNearlyAll = 0.9;
constexpr int kFewCandidates = 20;

// A rig's band and photometric check with their pixel limits for its image size.
struct RigFilters {
  StereoBand band;
  PhotometricCheck check;
};

struct FrameFeatures {
  Keypoints left_keypoints, right_keypoints;
  Descriptors left_descriptors, right_descriptors;
};

FrameFeatures ReadFrameFeatures(const Database& db, const FrameRow& f) {
  FrameFeatures out;
  out.left_keypoints = db.ReadKeypoints(f.left_image_id).value_or(Keypoints{});
  out.right_keypoints = db.ReadKeypoints(f.right_image_id).value_or(Keypoints{});
  out.left_descriptors = db.ReadDescriptors(f.left_image_id).value_or(Descriptors{});
  out.right_descriptors = db.ReadDescriptors(f.right_image_id).value_or(Descriptors{});
  for (const auto* d : {&out.left_descriptors, &out.right_descriptors}) {
    if (d->rows > 0 && d->cols != kDescriptorLength) {
      throw BadInput(db.Path() + ": frame " + f.name + " has descriptors of " +
                     std::to_string(d->cols) + " bytes; benthic-match needs 128-byte SIFT");
    }
  }
  if (out.left_keypoints.rows != out.left_descriptors.rows ||
      out.right_keypoints.rows != out.right_descriptors.rows) {
    throw BadInput(db.Path() + ": frame " + f.name +
                   " has different numbers of keypoints and descriptors (rerun benthic-features "
                   "with --force)");
  }
  return out;
}

FeatureMatches MatchFrame(const MatchContext& c, const FrameRow& frame, const FrameFeatures& f,
                          const StereoGeometry& g, const StereoBand& band,
                          const PhotometricCheck& check, StereoFilterCounts& counts) {
  const auto left = RectifyLeftKeypoints(g, f.left_keypoints);
  const auto right = RectifyRightKeypoints(g, f.right_keypoints);
  FeatureMatches matches =
      MatchStereo(left, f.left_descriptors, right, f.right_descriptors, band, &counts);
  if (check.enabled && !matches.empty()) {  // otherwise reads no image
    matches = CheckPhotometric(g, ReadGrey8(c.image_paths.at(frame.left_image_id)),
                               ReadGrey8(c.image_paths.at(frame.right_image_id)), left, right,
                               band.offset, matches, check);
    counts.photometric = counts.kept - static_cast<int>(matches.size());
    counts.kept = static_cast<int>(matches.size());
  }
  return matches;
}

// What each filter dropped, the largest first, with the option that sets it.
std::string DroppedText(const StereoFilterCounts& n, const StereoBand& band,
                        const PhotometricCheck& check) {
  std::vector<std::pair<int, std::string>> parts = {
      {n.coarse, fmt::format("--max-scale ({:.1f} px)", band.max_scale_px)},
      {n.shape, "the shape check (--max-scale-ratio, --max-angle)"},
      {n.gradient, fmt::format("the disparity gradient (--gradient-radius {:.0f} px)",
                               band.gradient.radius_px)},
      {n.photometric, fmt::format("the photometric check (--photometric-radius {} px, "
                                  "--photometric-max-offset {:.2f} px)",
                                  check.radius_px, check.max_offset_px)}};
  std::stable_sort(parts.begin(), parts.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string text;
  for (const auto& [count, what] : parts) {
    if (count > 0) text += (text.empty() ? "" : ", ") + std::to_string(count) + " by " + what;
  }
  return text;
}

// A frame whose filters dropped nearly every candidate says which did.
void WarnWhenNearlyAllDropped(const FrameRow& frame, const StereoFilterCounts& n,
                              const RigFilters& filters) {
  if (n.candidates < kFewCandidates || n.kept > (1 - kNearlyAll) * n.candidates) return;
  spdlog::warn("match: frame {}: the stereo filters kept {} of {} matches: dropped {}",
               frame.name, n.kept, n.candidates, DroppedText(n, filters.band, filters.check));
}

// Each rig's filters, their pixel limits for its image size (matching/stereo_limits.h).
std::map<RigId, RigFilters> FiltersFor(const std::map<RigId, StereoGeometry>& rigs,
                                       const MatchOptions& o) {
  std::map<RigId, RigFilters> out;
  for (const auto& [id, g] : rigs) {
    RigFilters f{o.band, o.photometric};
    const int width = g.Rig().left.width, height = g.Rig().left.height;
    ApplyStereoPixelLimits(o.limits, width, height, f.band, f.check);
    spdlog::info("match: stereo limits for {} x {} images ({:.2f} x those for {:.0f} px): "
                 "--max-scale {:.1f} px, --gradient-radius {:.0f} px, --photometric-radius {} px, "
                 "--photometric-max-offset {:.2f} px",
                 width, height, StereoSizeFactor(width, height), kStereoReferenceSize,
                 f.band.max_scale_px, f.band.gradient.radius_px, f.check.radius_px,
                 f.check.max_offset_px);
    out.emplace(id, f);
  }
  return out;
}

// The band of a rig for a depth range (metres).
StereoBand BandFor(const StereoGeometry& g, const StereoBand& base, double min_depth,
                   double max_depth) {
  StereoBand band = base;
  band.min_disparity = g.DisparityFromDepth(max_depth);
  band.max_disparity = g.DisparityFromDepth(min_depth);
  return band;
}

// A first pass over a sample of frames with a wide band, any positive disparity and a
// stricter ratio, measuring the calibration's row error and the depth range.
BandEstimate FirstPass(const Database& db, const std::vector<FrameRow>& frames,
                       const std::map<RigId, StereoGeometry>& rigs,
                       const std::map<RigId, RigFilters>& filters, const MatchOptions& o) {
  const std::size_t step = (frames.size() + kDepthSample - 1) / kDepthSample;
  std::vector<std::size_t> sample;
  for (std::size_t i = 0; i < frames.size(); i += step) sample.push_back(i);
  std::vector<FrameFeatures> features;
  for (std::size_t i : sample) features.push_back(ReadFrameFeatures(db, frames[i]));
  std::vector<std::vector<BandSample>> found(sample.size());
  tbb::parallel_for(std::size_t{0}, sample.size(), [&](std::size_t k) {
    const StereoGeometry& g = rigs.at(frames[sample[k]].rig_id);
    StereoBand wide = filters.at(frames[sample[k]].rig_id).band;
    wide.band_px = o.search_band_px;
    wide.ratio = std::min(o.band.ratio, 0.6);
    wide.min_disparity = 0.5;
    wide.max_disparity = 1e9;
    wide.gradient.enabled = false;  // the fit below is robust; sparse frames keep their samples
    const FrameFeatures& f = features[k];
    const auto left = RectifyLeftKeypoints(g, f.left_keypoints);
    const auto right = RectifyRightKeypoints(g, f.right_keypoints);
    for (const auto& [i, j] : MatchStereo(left, f.left_descriptors, right, f.right_descriptors, wide)) {
      found[k].push_back({left[i], left[i].row - right[j].row,
                          g.DepthFromDisparity(left[i].column - right[j].column)});
    }
  });
  std::vector<BandSample> all;
  for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
  return EstimateBand(all);
}

}  // namespace

StereoStepResult MatchStereoFrames(MatchContext& c, const std::vector<FrameRow>& frames,
                                   const std::map<RigId, StereoGeometry>& rigs) {
  StereoStepResult result;
  const std::vector<std::int64_t> done_ids = c.db.ReadTwoViewGeometryPairIds();
  const std::set<std::int64_t> done(done_ids.begin(), done_ids.end());
  std::vector<FrameRow> todo;
  for (const auto& f : frames) {
    if (!rigs.count(f.rig_id) || !f.right_image_id.Valid()) {
      throw BadInput(c.db.Path() + ": frame " + f.name + " has no rig or no right image");
    }
    if (!c.force && done.count(PairIdFromImageIds(f.left_image_id, f.right_image_id))) {
      ++result.skipped;
    } else {
      todo.push_back(f);
    }
  }
  if (todo.empty()) return result;
  const MatchOptions& o = c.options;
  std::map<RigId, RigFilters> filters = FiltersFor(rigs, o);
  result.min_depth = o.min_depth;
  result.max_depth = o.max_depth;
  if (o.min_depth == 0 || o.row_correction) {
    BandEstimate e;
    try {
      e = FirstPass(c.db, frames, rigs, filters, o);  // all frames: a resumed run measures the same band
    } catch (const BadInput& error) {
      if (o.min_depth == 0) throw;  // the depth range cannot be estimated either
      spdlog::warn("match: {}; the band stays where the calibration puts it", error.what());
      e.offset = RowOffset{};
    }
    if (o.row_correction) {
      for (auto& [id, f] : filters) f.band.offset = e.offset;
    }
    result.row_spread_px = e.row_spread_px;
    const StereoGeometry& g = rigs.begin()->second;
    const RectifiedPoint centre = g.RectifyLeft(
        Eigen::Vector2d(0.5 * g.Rig().left.width, 0.5 * g.Rig().left.height));
    result.row_error_px = e.offset.At(centre);
    spdlog::info("match: the calibration's epipolar rows are off by {:+.2f} px at the image centre "
                 "(slopes {:+.5f}, {:+.5f} px/px; spread {:.2f} px), from {} first-pass matches",
                 e.offset.At(centre), e.offset.b, e.offset.c, e.row_spread_px, e.inliers);
    if (o.min_depth == 0) {
      result.min_depth = e.min_depth;
      result.max_depth = e.max_depth;
      spdlog::info("match: estimated depth range {:.3f} to {:.3f} m (--min-depth/--max-depth set it)",
                   result.min_depth, result.max_depth);
    }
  }
  Progress progress(c.progress, "match", "stereo frames", todo.size());
  StereoFilterCounts total;
  for (std::size_t begin = 0; begin < todo.size(); begin += kBlock) {
    const std::size_t end = std::min(todo.size(), begin + kBlock);
    std::vector<FrameFeatures> features;
    for (std::size_t i = begin; i < end; ++i) features.push_back(ReadFrameFeatures(c.db, todo[i]));
    std::vector<FeatureMatches> matches(end - begin);
    std::vector<StereoFilterCounts> counts(end - begin);
    tbb::parallel_for(begin, end, [&](std::size_t i) {
      const StereoGeometry& g = rigs.at(todo[i].rig_id);
      const RigFilters& f = filters.at(todo[i].rig_id);
      matches[i - begin] =
          MatchFrame(c, todo[i], features[i - begin], g,
                     BandFor(g, f.band, result.min_depth, result.max_depth), f.check,
                     counts[i - begin]);
      progress.Advance();
    });
    Database::Transaction transaction(c.db);
    for (std::size_t i = begin; i < end; ++i) {
      const FrameRow& f = todo[i];
      const FeatureMatches& m = matches[i - begin];
      c.db.WriteMatches(f.left_image_id, f.right_image_id, m);
      c.db.WriteTwoViewGeometry(f.left_image_id, f.right_image_id, StereoPairGeometry(rigs.at(f.rig_id), m));
      result.matches += static_cast<long long>(m.size());
      total += counts[i - begin];
      WarnWhenNearlyAllDropped(f, counts[i - begin], filters.at(f.rig_id));
      if (m.empty()) spdlog::warn("match: frame {}: no stereo matches", f.name);
    }
    transaction.Commit();
    result.frames += static_cast<int>(end - begin);
  }
  progress.Finish();
  spdlog::info("match: stereo filters: {} of {} matches kept{}{}", total.kept, total.candidates,
               total.kept < total.candidates ? "; dropped " : "",
               DroppedText(total, filters.begin()->second.band, filters.begin()->second.check));
  return result;
}

}  // namespace benthic
