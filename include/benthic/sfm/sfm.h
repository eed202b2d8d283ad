#pragma once
// benthic-sfm: a sparse model (camera poses and 3D points) from a project's verified matches.
//
// The steps, in order:
//   1. the mode: stereo in a stereo project (one rig pose per frame, the right camera held at
//      the calibrated right_from_left: the model is metric), mono otherwise or with --mode mono
//      (every image its own camera, arbitrary scale)
//   2. the input: cameras, keypoints and the verified matches of two_view_geometries
//      (sfm/correspondences.h); tracks by union-find over every pair's matches (sfm/tracks.h)
//   3. incremental mapping (sfm/incremental_mapper.h): a start, then frame after frame by PnP,
//      triangulation (sfm/triangulation.h) and bundle adjustment with Ceres
//      (sfm/bundle_adjustment.h, sfm/cost_functions.h), which self-calibrates guessed cameras
//      in stages; then the self-calibration's degeneracy check and the check of the given
//      calibrations against the data (sfm/self_calibration.h)
//   4. the largest model goes to <project>/sparse/ in COLMAP's text format with benthic's rig
//      file (model/colmap_model.h, model/rig_file.h), with its figures in sparse/statistics.json
//      (sfm/model_statistics.h); with --all-models the others go to sparse/models/<n>/
//      (with --scale-bars FILE, before it is written: the largest model scaled so that the
//      bars' measured lengths agree with their true ones, sfm/scale_bars.h)
// Or, with --import-colmap DIR: a COLMAP sparse model mapped onto the project's images
// (sfm/import_model.h) is written to sparse/ the same way.
// An existing sparse/ is replaced only with --force; the new one is written beside it and put
// in place by renames, so a killed run leaves the old model or the new one.
#include <optional>
#include <string>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/sfm/correspondences.h"
#include "benthic/sfm/incremental_mapper.h"
#include "benthic/sfm/model_statistics.h"
#include "benthic/sfm/scale_bars.h"

namespace benthic {

struct SfmOptions {
  std::string mode = "auto";    // stereo, mono, or auto: the project's mode
  std::string import_colmap;    // a COLMAP sparse model folder to import instead of mapping
  std::string scale_bars;       // a scale-bars file (sfm/scale_bars.h) that sets the scale
  bool all_models = false;      // also write the models other than the largest
  bool colours = true;          // colour the points from the (colour-corrected) images
  CorrespondenceOptions correspondences;
  MapperOptions mapper;

  void Register(OptionRegistry& registry);  // every check is a registered range
};

struct SfmSummary {
  std::string mode;      // stereo, mono or imported
  std::string sparse_dir;
  ModelStatistics statistics;  // of the largest model
  std::optional<ScaleFit> scale_fit;  // with --scale-bars
  int input_frames = 0;
  int models = 0;
  std::vector<std::string> unregistered;  // the left (or only) image of each frame left out
  IntrinsicsReport intrinsics;  // of the largest model: self-calibration, the calibration check
};

SfmSummary RunSfm(const SfmOptions& options, const ToolContext& context);

// What an sfm run consumes: the mode (stereo, mono or imported), the features (core/stage_run.h's
// FeaturesDigest), the match run that made the verified pairs and the pairs, the files of the COLMAP model it imports (path, size, modification time)
// and, with --colours, the images the points' colours come from (core/stage_run.h); with
// --scale-bars, the scale-bars file's content.
std::string SfmInputsDigest(const SfmOptions& options, const Project& project);

// benthic-sfm as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo SfmToolInfo(const SfmOptions& options);

}  // namespace benthic
