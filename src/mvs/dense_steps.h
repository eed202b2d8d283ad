#pragma once
// The steps of one benthic-mvs run (mvs.h) over the state they share: the input, the reference
// views and their neighbours, and which depth maps are done.
#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/mvs/mvs.h"
#include "benthic/mvs/patchmatch.h"
#include "dense_layout.h"
#include "lru_cache.h"

namespace benthic {

class DenseSteps {
 public:
  DenseSteps(Project& project, const MvsOptions& options, const ToolContext& tool);

  DenseInput input;
  std::string engine;
  std::vector<int> references;  // views that get a depth map
  DepthRange fallback;          // for views that see too few sparse points
  DenseLayout layout;

  // Chooses the neighbours and writes the workspace's model and configuration files.
  void Begin(StageRunId run, const std::string& inputs_digest);
  // Step 2 of mvs.h for the references [first, end): the stereo maps, or PatchMatch's
  // photometric pass; then PatchMatch's geometric pass for every reference whose sources'
  // photometric maps exist (false when some do not yet).
  void ComputeDepthMaps(int first, int end, MvsSummary& summary);
  bool GeometricPass();
  // Steps 3 and 4 for every reference whose inputs exist; false when some maps (of other image
  // ranges) are still missing.
  bool FilterDepthMaps(MvsSummary& summary);
  bool Fuse(MvsSummary& summary);

 private:
  void Refresh();  // the runs and maps recorded in the database
  bool Done(const char* variant, int view) const;
  void Record(const char* variant, int view, const std::string& path);
  DepthMap ComputeOne(int view);
  struct Problem;
  // The reference from `views` unless given.
  Problem ProblemOf(std::size_t r, LruCache<MvsView>& views,
                    std::shared_ptr<const MvsView> reference = nullptr);
  DepthRange RangeOf(int view) const;
  std::shared_ptr<const MvsView> LoadView(int view);
  static std::shared_ptr<const MvsView> ViewFrom(const DenseView& v, const RgbImage& undistorted);

  Project& project_;
  const MvsOptions& o_;
  const ToolContext& tool_;
  StageRunId run_;
  std::string digest_;
  std::map<StageRunId, StageRunRow> runs_;
  std::map<std::string, std::map<ImageId, ImageVariantRow>> variants_;
  std::vector<std::vector<int>> neighbours_;  // per reference position: reference views
  std::vector<std::vector<int>> sources_;     // per reference position: any views, partner first
  std::map<int, std::size_t> position_;       // view -> its position in references
  std::set<int> in_range_;                    // the views of this run's --image-range
};

}  // namespace benthic
