#pragma once
// benthic-colour: colour correction of a project's images.
//
// The steps, in order:
//   1. the project's images (originals below the image root; never changed)
//   2. per-survey statistics (--stats per-survey): one pass over every image of each camera,
//      merged into one ChannelStats per camera                         (colour/greyworld.h)
//   3. for each image, in parallel: decode (OpenImageIO), statistics (per image, unless
//      per-survey), the Greyworld or white-balance transform, optional CLAHE on lightness,
//      and the corrected copy written to <project>/images/colour/<name> with the original's
//      bit depth, format and metadata
//   4. each copy recorded in image_variants (variant "colour"), so that later stages read it;
//      with --skip-bad, unreadable images are recorded in image_problems and the rest go on
// Images already corrected (recorded and present) are skipped unless --force, so a killed run
// is finished by the next.
#include <string>

#include "benthic/colour/greyworld.h"
#include "benthic/core/options.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"

namespace benthic {

struct ColourOptions {
  std::string method = "greyworld";  // greyworld, white-balance
  std::string stats = "per-image";   // per-image, per-survey (one correction per camera)
  double target_mean = 0.5;          // greyworld: the mean every channel is brought to, [0, 1]
  double target_std = 0.2;           // greyworld: the least common standard deviation, (0, 0.5]
  StatsOptions statistics;           // robust statistics (see greyworld.h)
  bool clahe = false;                // CLAHE on lightness after the correction
  double clahe_clip = 2.0;           // CLAHE contrast limit
  int clahe_tiles = 8;               // CLAHE tiles along each side
  bool skip_bad = false;             // record unreadable images and go on, instead of failing

  void Register(OptionRegistry& registry);  // every check is a registered range
};

struct ColourSummary {
  int corrected = 0;
  int skipped = 0;  // already corrected
  int bad = 0;      // unreadable, with --skip-bad
};

ColourSummary CorrectColours(const ColourOptions& options, const ToolContext& context);

// What a colour run consumes: every original image's path, size and modification time
// (core/stage_run.h: compared with the last run's to tell whether it is up to date).
std::string ColourInputsDigest(const Project& project);

// Where benthic-colour writes the corrected copy of an image, relative to the project.
std::string ColourImagePath(const std::string& image_name);

// benthic-colour as a tool: its name, stage, --help summary and, for --status, the digest of its
// inputs and what of its output is missing (`options` must outlive the result). The tool's main
// and benthic-run (which asks every stage --status in its own process) both use it.
ToolInfo ColourToolInfo(const ColourOptions& options);

}  // namespace benthic
