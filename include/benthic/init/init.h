#pragma once
// benthic-init: creates a project from a survey's images and its calibration.
//
// The steps, in order:
//   1. ListImages       the left and right images (a folder, or a glob within one folder),
//                       or the images of a mono survey                 (init/image_list.h)
//   2. PairImages       left with right by the key --pair-regex captures from each file
//                       name; unpaired images are an error unless --drop-unpaired
//                                                                      (init/pairing.h)
//   3. ReadStereoCalibration / ReadCameraCalibration                   (camera/calibration.h)
//   4. ProbeImages      every header read with OpenImageIO (every pixel with --verify full),
//                       in parallel; each size checked against the calibration
//   5. WriteProject     cameras, images, rig and frames written to a new database beside
//                       <project>/database.db, with this run's stage_runs row, then put in
//                       place by one atomic rename
// Any bad input stops the run before step 5, so an existing project is never touched.
#include <string>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"

namespace benthic {

struct InitOptions {
  std::string left;                      // left images: a folder or a glob ('shots/L*.jpg')
  std::string right;                     // right images: a folder or a glob
  std::string images;                    // mono project: the images (folder or glob)
  std::vector<std::string> calibration;  // OpenCV YAML/XML calibration file(s)
  std::string translation_unit = "m";    // unit of T in the calibration: m, cm, mm
  std::string pair_regex = R"((\d+)\D*$)";  // group 1 is the pairing key (default: last number)
  bool drop_unpaired = false;            // continue without images that have no partner
  std::string verify = "header";         // header: read headers; full: decode every image

  void Register(OptionRegistry& registry);
  void Check() const;
};

struct InitSummary {
  std::string mode;        // "stereo" or "mono"
  std::string image_root;  // what images.name is relative to
  int frames = 0;
  int images = 0;
  double baseline_m = 0;   // stereo only
  std::vector<std::string> dropped;  // unpaired images left out (--drop-unpaired)
};

// Runs the steps above. Throws BadInput for bad input (nothing written).
InitSummary CreateProject(const InitOptions& options, const ToolContext& context);

// What an init run consumes: the calibration files' bytes and each listed image's path, size
// and modification time (steps 1-2 only: nothing is decoded; core/stage_run.h).
std::string InitInputsDigest(const InitOptions& options);

// benthic-init as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo InitToolInfo(const InitOptions& options);

}  // namespace benthic
