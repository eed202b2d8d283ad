#pragma once
// The two steps of benthic-match (internal to the matching module; see matching/matching.h).
#include <map>
#include <vector>

#include "benthic/camera/camera.h"
#include "benthic/camera/stereo_geometry.h"
#include "benthic/core/database.h"
#include "benthic/core/progress.h"
#include "benthic/matching/matching.h"

namespace benthic {

// What both steps share: the database (one writer at a time) and the run's settings.
struct MatchContext {
  Database& db;
  const MatchOptions& options;
  bool force = false;
  ProgressSink& progress;
  std::map<CameraId, Camera> cameras;
  std::map<ImageId, CameraId> camera_of;
  std::map<ImageId, std::string> image_paths;  // what the photometric check reads
};

struct StereoStepResult {
  int frames = 0;
  long long matches = 0;
  int skipped = 0;
  double min_depth = 0, max_depth = 0;
  double row_error_px = 0;   // the calibration's row error at the image centre (first pass)
  double row_spread_px = 0;  // the first pass's row residual spread
};

// Stereo-matches every frame of `frames` whose pair is not done yet.
StereoStepResult MatchStereoFrames(MatchContext& context, const std::vector<FrameRow>& frames,
                                   const std::map<RigId, StereoGeometry>& rigs);

struct AcrossStepResult {
  int pairs = 0;
  int verified = 0;
  long long inliers = 0;
  int skipped = 0;
};

// Matches across frames: `units` are the frames in survey order, each with the images that
// take part; `within_units` also pairs the images of one unit (mono mode).
AcrossStepResult MatchAcrossFrames(MatchContext& context,
                                   const std::vector<std::vector<ImageId>>& units,
                                   bool within_units);

}  // namespace benthic
