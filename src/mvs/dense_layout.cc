#include "dense_layout.h"

#include <filesystem>

#include "benthic/core/atomic_file.h"
#include "benthic/model/colmap_model.h"

namespace fs = std::filesystem;

namespace benthic {

DenseLayout::DenseLayout(std::string project_dir)
    : project_dir_(std::move(project_dir)), dir_((fs::path(project_dir_) / "dense").string()) {}

std::string DenseLayout::Image(const std::string& name) const {
  return (fs::path(dir_) / "images" / name).string();
}
std::string DenseLayout::PhotometricDepth(const std::string& name) const {
  return (fs::path(dir_) / "depth" / "photometric" / (name + ".depth")).string();
}
std::string DenseLayout::RawDepth(const std::string& name) const {
  return (fs::path(dir_) / "depth" / "raw" / (name + ".depth")).string();
}
std::string DenseLayout::Depth(const std::string& name) const {
  return (fs::path(dir_) / "depth" / (name + ".depth")).string();
}
std::string DenseLayout::ColmapDepth(const std::string& name) const {
  return (fs::path(dir_) / "stereo" / "depth_maps" / (name + ".geometric.bin")).string();
}
std::string DenseLayout::ColmapNormal(const std::string& name) const {
  return (fs::path(dir_) / "stereo" / "normal_maps" / (name + ".geometric.bin")).string();
}
std::string DenseLayout::Fused() const { return (fs::path(dir_) / "fused.ply").string(); }
std::string DenseLayout::FusedVisibility() const { return Fused() + ".vis"; }
std::string DenseLayout::Relative(const std::string& path) const {
  return fs::relative(path, project_dir_).generic_string();
}

void WriteDenseModel(const DenseLayout& layout, const DenseInput& input,
                     const std::vector<int>& references,
                     const std::vector<std::vector<int>>& sources) {
  const Reconstruction undistorted = UndistortedModel(input.model);
  const std::string sparse = (fs::path(layout.Dir()) / "sparse").string();
  WriteColmapTextModel(sparse, undistorted);
  std::string fusion, patch_match;
  for (std::size_t r = 0; r < references.size(); ++r) {
    const std::string& name = input.views[references[r]].name;
    fusion += name + "\n";
    patch_match += name + "\n";
    for (std::size_t s = 0; s < sources[r].size(); ++s) {
      patch_match += (s > 0 ? ", " : "") + input.views[sources[r][s]].name;
    }
    patch_match += "\n";
  }
  const fs::path stereo = fs::path(layout.Dir()) / "stereo";
  fs::create_directories(stereo);
  WriteFileAtomic((stereo / "fusion.cfg").string(), fusion);
  WriteFileAtomic((stereo / "patch-match.cfg").string(), patch_match);
}

}  // namespace benthic
