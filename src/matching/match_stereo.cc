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
                          const StereoGeometry& g, const StereoBand& band) {
  const auto left = RectifyLeftKeypoints(g, f.left_keypoints);
  const auto right = RectifyRightKeypoints(g, f.right_keypoints);
  const FeatureMatches matches = MatchStereo(left, f.left_descriptors, right, f.right_descriptors, band);
  const PhotometricCheck& check = c.options.photometric;
  if (!check.enabled || matches.empty()) return matches;  // reads no image
  return CheckPhotometric(g, ReadGrey8(c.image_paths.at(frame.left_image_id)),
                          ReadGrey8(c.image_paths.at(frame.right_image_id)), left, right,
                          band.offset, matches, check);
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
                       const std::map<RigId, StereoGeometry>& rigs, const MatchOptions& o) {
  const std::size_t step = (frames.size() + kDepthSample - 1) / kDepthSample;
  std::vector<std::size_t> sample;
  for (std::size_t i = 0; i < frames.size(); i += step) sample.push_back(i);
  std::vector<FrameFeatures> features;
  for (std::size_t i : sample) features.push_back(ReadFrameFeatures(db, frames[i]));
  std::vector<std::vector<BandSample>> found(sample.size());
  tbb::parallel_for(std::size_t{0}, sample.size(), [&](std::size_t k) {
    const StereoGeometry& g = rigs.at(frames[sample[k]].rig_id);
    StereoBand wide = o.band;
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
  StereoBand band = o.band;
  result.min_depth = o.min_depth;
  result.max_depth = o.max_depth;
  if (o.min_depth == 0 || o.row_correction) {
    BandEstimate e;
    try {
      e = FirstPass(c.db, frames, rigs, o);  // all frames: a resumed run measures the same band
    } catch (const BadInput& error) {
      if (o.min_depth == 0) throw;  // the depth range cannot be estimated either
      spdlog::warn("match: {}; the band stays where the calibration puts it", error.what());
      e.offset = RowOffset{};
    }
    if (o.row_correction) band.offset = e.offset;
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
  for (std::size_t begin = 0; begin < todo.size(); begin += kBlock) {
    const std::size_t end = std::min(todo.size(), begin + kBlock);
    std::vector<FrameFeatures> features;
    for (std::size_t i = begin; i < end; ++i) features.push_back(ReadFrameFeatures(c.db, todo[i]));
    std::vector<FeatureMatches> matches(end - begin);
    tbb::parallel_for(begin, end, [&](std::size_t i) {
      const StereoGeometry& g = rigs.at(todo[i].rig_id);
      matches[i - begin] = MatchFrame(c, todo[i], features[i - begin], g,
                                      BandFor(g, band, result.min_depth, result.max_depth));
      progress.Advance();
    });
    Database::Transaction transaction(c.db);
    for (std::size_t i = begin; i < end; ++i) {
      const FrameRow& f = todo[i];
      const FeatureMatches& m = matches[i - begin];
      c.db.WriteMatches(f.left_image_id, f.right_image_id, m);
      c.db.WriteTwoViewGeometry(f.left_image_id, f.right_image_id, StereoPairGeometry(rigs.at(f.rig_id), m));
      result.matches += static_cast<long long>(m.size());
      if (m.empty()) spdlog::warn("match: frame {}: no stereo matches", f.name);
    }
    transaction.Commit();
    result.frames += static_cast<int>(end - begin);
  }
  progress.Finish();
  return result;
}

}  // namespace benthic
