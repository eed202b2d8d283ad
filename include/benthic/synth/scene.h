#pragma once
// Synthetic scenes: metric ground-truth surfaces with a procedural albedo, and the survey path
// flown over them. World frame: x along the survey's long direction, y across it, z up, metres.
//
//   tank      a 1.22 m x 2.14 m base board (2 cm thick) with three rock-like shapes up to 0.3 m
//             tall, on a tank floor; a straight survey along the 2.14 m edge at 1.6 m above
//             the board, camera axis perpendicular to the floor
//   transect  a rugose seafloor about 10 m x 3 m: sediment ripples and boulders; a two-leg
//             lawnmower path at 2-3 m altitude with small roll, pitch, yaw and altitude noise
//   plane     a flat textured 2 m x 2 m board at z = 0, for calibration and unit checks
//
// Every surface is a height field z = h(x, y) meshed on a regular grid; its albedo is baked into
// a texture over the same (x, y) footprint, band-limited to the texel size.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "benthic/camera/rigid3d.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/water/water.h"

namespace benthic {

// Linear reflectance per channel on a regular grid over (x, y); bilinear between texels.
class AlbedoMap {
 public:
  AlbedoMap() = default;
  AlbedoMap(double x0, double y0, double texel_m, int nx, int ny);
  Rgb At(double x, double y) const;
  void Set(int i, int j, const Rgb& value);
  double TexelM() const { return texel_m_; }
  double X0() const { return x0_; }  // texel (i, j) lies at (X0 + i * TexelM, Y0 + j * TexelM)
  double Y0() const { return y0_; }
  int Nx() const { return nx_; }
  int Ny() const { return ny_; }

 private:
  double x0_ = 0, y0_ = 0, texel_m_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<float> data_;  // rgb; y varies fastest (see Set)
};

struct Scene {
  std::string name;
  // The surface: vertices at single precision (what Embree intersects, so that the renderer's
  // hits and its shading see one surface), unit normals, colours the linear reflectance.
  TriangleMesh mesh;
  AlbedoMap albedo;
  std::vector<Rigid3d> rig_from_world;  // one pose per frame (the rig frame is the left camera)
};

struct SceneSpec {
  std::string name = "tank";  // tank, transect, plane
  std::uint64_t seed = 7;
  int frames = 80;
  double baseline_m = 0.25;   // to centre the rig on the survey line
  // Half-extent of one camera's footprint on the floor at the survey altitude, as a fraction of
  // the altitude (tan of the half field of view), across (x) and along (y) the image.
  double footprint_tan_x = 0.5;
  double footprint_tan_y = 0.4;
  double texel_m = 0.001;     // albedo texture spacing; detail finer than 2 texels is left out
};

std::vector<std::string> SceneNames();
// Throws BadInput for an unknown scene name or non-positive sizes.
Scene MakeScene(const SceneSpec& spec);

// The nominal camera-to-floor distance of a scene's survey (for exposure and texel sizes).
double NominalAltitudeM(const std::string& scene);

}  // namespace benthic
