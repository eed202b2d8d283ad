#pragma once
// Where each file of the dense workspace lives (<project>/dense/, COLMAP's layout plus benthic's
// own depth maps), and the workspace's model and configuration files.
#include <string>
#include <vector>

#include "benthic/mvs/workspace.h"

namespace benthic {

class DenseLayout {
 public:
  explicit DenseLayout(std::string project_dir);

  const std::string& Dir() const { return dir_; }
  std::string Image(const std::string& name) const;         // images/<name>
  std::string PhotometricDepth(const std::string& name) const;  // depth/photometric/<name>.depth
  std::string RawDepth(const std::string& name) const;      // depth/raw/<name>.depth
  std::string Depth(const std::string& name) const;         // depth/<name>.depth
  std::string ColmapDepth(const std::string& name) const;   // stereo/depth_maps/<name>.geometric.bin
  std::string ColmapNormal(const std::string& name) const;  // stereo/normal_maps/<name>.geometric.bin
  std::string Fused() const;                                // fused.ply
  std::string FusedVisibility() const;                      // fused.ply.vis
  // A path of the workspace relative to the project (what image_variants records).
  std::string Relative(const std::string& path) const;

 private:
  std::string project_dir_;
  std::string dir_;
};

// The undistorted model (sparse/), and stereo/fusion.cfg (the reference views' names) and
// stereo/patch-match.cfg (each reference view's name, then its source views' names), so that
// COLMAP's stereo_fusion and patch_match_stereo find their way in the workspace.
void WriteDenseModel(const DenseLayout& layout, const DenseInput& input,
                     const std::vector<int>& references,
                     const std::vector<std::vector<int>>& sources);

}  // namespace benthic
