#pragma once
// A point cloud with optional per-point properties, as the dense stages make and use it, and its
// files: PLY (ply.h) and COLMAP's visibility file (fused.ply.vis).
//
// PLY: the element `vertex` with `x y z` (written as float, read as any type), and, each only
// when present: `nx ny nz` (float), `red green blue` (uchar 0..255; float 0..1 is read too),
// `scale` (float, metres: the sample's footprint on the surface; MVE's name `value` is read
// too), `confidence` (float) and, for a cloud with views, `views` (uchar: how many images see
// the point, 255 for 255 or more; COLMAP's reader takes no other integer type; written for viewers and scripts, not read back: the visibility file says which).
// Other elements and properties are ignored on reading.
//
// Visibility file (COLMAP's fused.ply.vis), little-endian binary: uint64 number of points, then
// per point uint32 number of images and that many uint32 image indices. The indices are those
// of the images in the dense workspace's model, in COLMAP's order.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace benthic {

struct PointCloud {
  std::vector<Eigen::Vector3d> positions;  // metres
  std::vector<Eigen::Vector3f> normals;    // unit; empty when none
  std::vector<Eigen::Vector3f> colours;    // 0..1 (an 8-bit value / 255); empty when none
  std::vector<float> scales;               // metres; empty when none
  std::vector<float> confidences;          // empty when none
  // The images that see each point: point i's are view_indices[view_offsets[i] ..
  // view_offsets[i + 1]). Both empty when none; else view_offsets has size() + 1 entries.
  std::vector<std::uint32_t> view_offsets;
  std::vector<std::uint32_t> view_indices;

  std::size_t size() const { return positions.size(); }
  bool HasNormals() const { return !normals.empty(); }
  bool HasColours() const { return !colours.empty(); }
  bool HasScales() const { return !scales.empty(); }
  bool HasConfidences() const { return !confidences.empty(); }
  bool HasViews() const { return !view_offsets.empty(); }
  std::span<const std::uint32_t> Views(std::size_t i) const {
    return {view_indices.data() + view_offsets[i], view_offsets[i + 1] - view_offsets[i]};
  }
  // Appends point i's views (call once per point, in order, after the first point's).
  void AddViews(std::span<const std::uint32_t> views);
};

// InternalError when an optional property is present but not of size() (or views are
// inconsistent); the writers call it.
void CheckPointCloud(const PointCloud& cloud);

// Reads a PLY point cloud (a mesh's faces are ignored). BadInput naming the file when it is not
// a PLY file, has no vertex element with x, y, z, or holds a non-finite coordinate.
PointCloud ReadPointCloud(const std::string& path);

// Writes binary little-endian PLY, atomically, with the properties the cloud has (views go to
// the visibility file, not the PLY). `comments` go into the header.
void WritePointCloud(const std::string& path, const PointCloud& cloud,
                     const std::vector<std::string>& comments = {});

// COLMAP's visibility file. Reading fills cloud.view_offsets and view_indices; BadInput naming
// the file when it is truncated, longer than it says or counts other points than the cloud has.
void ReadVisibility(const std::string& path, PointCloud& cloud);
void WriteVisibility(const std::string& path, const PointCloud& cloud);

}  // namespace benthic
