#pragma once
// benthic-match: the matches between a project's images, verified, for structure from motion.
//
// The steps, in order:
//   1. the mode: stereo in a stereo project (unless --mono), mono otherwise; every image used
//      must have features (benthic-features)
//   2. stereo frames (stereo mode): each frame's left and right features, on the rig's
//      rectified grid (camera/stereo_geometry.h, matching/rectified_keypoints.h), matched inside
//      the band around the epipolar line and the disparity range of the depth range
//      (matching/stereo_matcher.h); a first pass over a sample of frames with a wide band
//      measures the calibration's row error and, unless --min-depth/--max-depth give it, the
//      depth range (matching/band_estimate.h); the matches' patches must then correlate at
//      their disparity in the images (the colour-corrected copies where they exist;
//      matching/photometric_check.h); stored with the rig's calibrated geometry
//      (matching/rectified_keypoints.h)
//   3. frame pairs across the survey: exhaustive, sequential or by retrieval
//      (matching/pair_selection.h, matching/vocabulary.h); left images only in stereo mode,
//      both with --all-images; every image as its own camera in mono mode (including the two
//      images of a stereo frame)
//   4. each image pair: FLANN descriptor matching with the ratio test and cross check
//      (matching/descriptor_matcher.h), then verification by an essential matrix with the
//      known intrinsics (matching/two_view.h); stored as matches and two_view_geometries
// Pairs already in two_view_geometries are skipped unless --force; results are written in
// blocks, each in one transaction, so a killed run resumes where it stopped.
#include <string>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"
#include "benthic/matching/descriptor_matcher.h"
#include "benthic/matching/photometric_check.h"
#include "benthic/matching/stereo_limits.h"
#include "benthic/matching/stereo_matcher.h"
#include "benthic/matching/two_view.h"
#include "benthic/matching/vocabulary.h"

namespace benthic {

struct MatchOptions {
  bool stereo = false;         // ask for stereo matching (the default in stereo projects)
  bool mono = false;           // ignore the rig: every image an independent camera
  StereoBand band;             // stereo: band, ratio, distance limit, mutual check
  PhotometricCheck photometric;  // stereo: the images must agree at the match's disparity
  StereoPixelLimits limits;    // stereo: the band's and the check's pixel limits (0: scaled
                               // with the image size, matching/stereo_limits.h)
  double min_depth = 0;        // stereo: nearest depth (m); 0 with max_depth 0: estimated
  double max_depth = 0;        // stereo: farthest depth (m)
  double search_band_px = 8;   // stereo: half-width of the first pass's band (calibration error)
  bool row_correction = true;  // stereo: remove the calibration's row error the first pass measures
  std::string pairs = "exhaustive";  // exhaustive, sequential, retrieval
  int overlap = 10;            // sequential: frames matched after each frame
  int retrieval_k = 20;        // retrieval: most similar frames matched with each frame
  VocabularyOptions vocabulary;  // retrieval: the visual words
  bool all_images = false;     // stereo: match both images of each frame across frames
  DescriptorMatchOptions descriptors;  // across frames: ratio, distance, cross check, FLANN
  int trees = 4;               // FLANN kd-trees per image
  VerifyOptions verify;        // across frames: USAC essential matrix
  int seed = 0;                // retrieval's k-means and FLANN's random choices

  void Register(OptionRegistry& registry);
  void Check() const;
};

struct MatchSummary {
  std::string mode;            // stereo or mono
  int stereo_frames = 0;       // frames matched left-right by this run
  long long stereo_matches = 0;
  double min_depth = 0, max_depth = 0;  // the depth range used (stereo)
  double row_error_px = 0;     // the calibration's epipolar row error at the image centre (stereo)
  double row_spread_px = 0;    // spread of the first pass's rows about the fitted error
  int pairs_matched = 0;       // image pairs across frames matched by this run
  int pairs_verified = 0;      // of those, with a verified geometry
  long long verified_matches = 0;
  int skipped = 0;             // pairs (stereo or not) already done
};

MatchSummary MatchProject(const MatchOptions& options, const ToolContext& context);

// What a match run consumes: the features in the project (core/stage_run.h's FeaturesDigest:
// the features run that made them and each image's keypoint count).
std::string MatchInputsDigest(const Database& db);

// benthic-match as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo MatchToolInfo(const MatchOptions& options);

}  // namespace benthic
