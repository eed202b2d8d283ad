#pragma once
// benthic-mvs: dense depth maps from a project's sparse model, filtered against each other and
// fused into an oriented point cloud with a per-point scale. docs/mvs.md describes it.
//
// The steps, in order, each written into <project>/dense/ in COLMAP's dense workspace layout:
//   1. the workspace: the model's images undistorted (images/<name>, from the colour-corrected
//      copies where they exist) and the undistorted model (sparse/), with stereo/fusion.cfg and
//      stereo/patch-match.cfg naming the images and their neighbours
//   2. a depth map per reference view (the left image of each stereo frame with --engine stereo):
//      depth/raw/<name>.depth, benthic's format (image/depth_map.h)
//   3. the multi-view check against the neighbouring views' maps and the other filters:
//      depth/<name>.depth, exported for COLMAP's tools as stereo/depth_maps/<name>.geometric.bin
//      and stereo/normal_maps/<name>.geometric.bin
//   4. fusion: fused.ply (binary: position, normal, colour, scale, confidence, views) and
//      fused.ply.vis (COLMAP's visibility file)
// Each depth map is written atomically and recorded (image_variants "depth-raw" and "depth",
// with the run that wrote it); a later run with the same options and inputs reuses it, so a
// killed run resumes; --force redoes everything. --image-range computes only some reference
// views' maps (for sharding); the filter and fusion steps run once every map they need exists.
#include <string>

#include "benthic/core/options.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/mvs/depth_filter.h"
#include "benthic/mvs/fusion.h"
#include "benthic/mvs/patchmatch.h"
#include "benthic/mvs/stereo_engine.h"

namespace benthic {

struct MvsOptions {
  std::string engine = "auto";  // stereo, patchmatch, or auto: stereo for a stereo model
  std::string image_range;      // "FIRST:END" of the reference views (0-based, END excluded)
  int neighbours = 6;           // views a reference view is checked against and fused with
  double min_angle_deg = 2;     // neighbours' triangulation angle that counts fully
  double range_margin = 0.2;    // the depth range's widening beyond the sparse points
  StereoOptions stereo;
  PatchMatchOptions patchmatch;
  DepthFilterOptions filter;
  FusionOptions fusion;

  void Register(OptionRegistry& registry);
  void Check() const;  // PatchMatch's options that contradict each other
};

struct MvsSummary {
  std::string engine;
  std::string dense_dir;
  int views = 0;          // reference views (depth maps) of the model
  int computed = 0;       // depth maps computed in this run
  int reused = 0;         // depth maps of an earlier run with the same work
  bool fused = false;     // false when maps of other shards are still missing
  FusionSummary fusion;
  std::size_t raw_pixels = 0, filtered_pixels = 0;  // over the maps filtered in this run
};

MvsSummary RunMvs(const MvsOptions& options, const ToolContext& context);

// What an mvs run consumes: the sparse model's files and the images its views are read from
// (path, size and modification time of each).
std::string MvsInputsDigest(const Project& project);

// benthic-mvs as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo MvsToolInfo(const MvsOptions& options);

}  // namespace benthic
