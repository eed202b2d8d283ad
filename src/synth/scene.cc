#include "benthic/synth/scene.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <tbb/parallel_for.h>

#include "benthic/core/error.h"
#include "benthic/synth/noise.h"

namespace benthic {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Box {
  double x0, y0, x1, y1;
};

// A scene as functions of (x, y): the height and the albedo, the latter band-limited to
// wavelengths of at least `min_wavelength` metres.
struct HeightField {
  std::function<double(double, double)> height;
  std::function<Rgb(double, double, double)> albedo;
  double mesh_spacing_m;
};

double SmoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Rgb Mix(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}
Rgb Scale(const Rgb& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Rgb Clamp01(const Rgb& a) {
  return {std::clamp(a[0], 0.0, 1.0), std::clamp(a[1], 0.0, 1.0), std::clamp(a[2], 0.0, 1.0)};
}

// Noise limited to wavelengths between `coarsest` and max(`finest`, 2 texels).
double BandFbm(std::uint64_t seed, double x, double y, double coarsest, double finest,
               double min_wavelength) {
  const double limit = std::max(finest, min_wavelength);
  if (limit >= coarsest) return 0.0;
  const int octaves = 1 + static_cast<int>(std::floor(std::log2(coarsest / limit)));
  return Fbm2(seed, x, y, coarsest, octaves, 2.0, 0.55);
}

// Dots smaller than two texels would alias: they fade out as the texel grows.
double BandSpeckles(std::uint64_t seed, double x, double y, double density, double radius,
                    double min_wavelength) {
  const double visibility = SmoothStep(0.5 * min_wavelength, min_wavelength, 2 * radius);
  return visibility > 0 ? visibility * Speckles(seed, x, y, density, radius) : 0.0;
}

// Rock: grey-brown with iron staining, mottled grain, pale lichen, dark pits; texture at all
// scales from the rock's size down to the grain.
Rgb RockAlbedo(std::uint64_t seed, double x, double y, double mw) {
  const double tone = BandFbm(seed + 1, x, y, 0.12, 0.0015, mw);
  const double grain = BandFbm(seed + 7, x, y, 0.012, 0.0012, mw);
  const double stain = SmoothStep(0.0, 0.6, BandFbm(seed + 2, x, y, 0.25, 0.01, mw));
  Rgb c = Mix({0.34, 0.32, 0.29}, {0.46, 0.30, 0.19}, stain);
  c = Scale(c, std::max(0.1, 1.0 + 0.6 * tone + 0.45 * grain));
  const double lichen = SmoothStep(0.35, 0.55, BandFbm(seed + 8, x, y, 0.04, 0.003, mw));
  c = Mix(c, {0.66, 0.64, 0.46}, 0.7 * lichen);
  c = Mix(c, {0.62, 0.60, 0.42}, 0.6 * BandSpeckles(seed + 3, x, y, 300, 0.003, mw));
  c = Mix(c, {0.08, 0.07, 0.06}, 0.6 * BandSpeckles(seed + 4, x, y, 900, 0.0015, mw));
  return Clamp01(c);
}

// Sediment: sand with grain, shell fragments and darker organic patches.
Rgb SedimentAlbedo(std::uint64_t seed, double x, double y, double mw, double trough) {
  const double grain = BandFbm(seed + 11, x, y, 0.05, 0.0012, mw);
  const double patch = SmoothStep(0.1, 0.7, BandFbm(seed + 12, x, y, 0.8, 0.02, mw));
  Rgb c = Mix({0.58, 0.51, 0.39}, {0.36, 0.33, 0.24}, 0.6 * patch + 0.3 * trough);
  const double pebbles = SmoothStep(0.2, 0.5, BandFbm(seed + 15, x, y, 0.03, 0.002, mw));
  c = Scale(c, std::max(0.1, 1.0 + 0.35 * grain - 0.25 * pebbles));
  c = Mix(c, {0.88, 0.85, 0.78}, 0.8 * BandSpeckles(seed + 13, x, y, 500, 0.0025, mw));
  c = Mix(c, {0.15, 0.13, 0.10}, 0.5 * BandSpeckles(seed + 14, x, y, 1200, 0.0015, mw));
  return Clamp01(c);
}

// Concrete tank floor: grey, low contrast, fine aggregate.
Rgb FloorAlbedo(std::uint64_t seed, double x, double y, double mw) {
  const double tone = BandFbm(seed + 21, x, y, 0.3, 0.002, mw);
  Rgb c = Scale({0.42, 0.42, 0.40}, 1.0 + 0.25 * tone);
  c = Mix(c, {0.25, 0.25, 0.24}, 0.5 * BandSpeckles(seed + 22, x, y, 4000, 0.002, mw));
  return Clamp01(c);
}

struct Rock {
  double cx, cy, a, b, angle, height;
};

// The height a rock adds at (x, y), and how far inside its footprint (x, y) is (0 outside).
double RockHeight(const Rock& r, std::uint64_t seed, double x, double y) {
  const double c = std::cos(r.angle), s = std::sin(r.angle);
  const double u = (c * (x - r.cx) + s * (y - r.cy)) / r.a;
  const double v = (-s * (x - r.cx) + c * (y - r.cy)) / r.b;
  if (u * u + v * v >= 1.18 * 1.18) return 0.0;  // beyond the lumpiest outline: skip the noise
  // A lumpy outline: the radius varies around the rock.
  const double wobble = 1.0 + 0.18 * GradientNoise2(seed, 2.0 * u + 7.0, 2.0 * v - 3.0);
  const double rr = (u * u + v * v) / (wobble * wobble);
  if (rr >= 1.0) return 0.0;
  // Steep flanks, but a finite slope at the foot so that the height field's grid does not
  // cut a saw-tooth outline.
  const double dome = std::pow(1.0 - rr, 0.9);
  const double lumps = 1.0 + 0.2 * Fbm2(seed + 5, x, y, 0.12, 4);
  const double rough = 0.003 * Fbm2(seed + 6, x, y, 0.02, 3);
  return std::max(0.0, r.height * dome * lumps + rough * dome);
}

HeightField TankField(std::uint64_t seed) {
  const std::vector<Rock> rocks = {{0.52, 0.62, 0.24, 0.18, 0.3, 0.30},
                                   {1.10, 0.40, 0.20, 0.16, -0.6, 0.22},
                                   {1.66, 0.78, 0.26, 0.19, 1.1, 0.26}};
  constexpr double kBoardLength = 2.14, kBoardWidth = 1.22, kBoardThickness = 0.02;
  const auto board = [=](double x, double y) {
    const double e = 0.004;  // the board's edge is rounded over 4 mm
    return kBoardThickness * SmoothStep(-e, e, x) * SmoothStep(-e, e, kBoardLength - x) *
           SmoothStep(-e, e, y) * SmoothStep(-e, e, kBoardWidth - y);
  };
  const auto rock_height = [=](double x, double y) {
    double h = 0;
    for (std::size_t i = 0; i < rocks.size(); ++i) {
      h = std::max(h, RockHeight(rocks[i], seed + 100 * (i + 1), x, y));
    }
    return h;
  };
  HeightField f;
  f.mesh_spacing_m = 0.005;
  f.height = [=](double x, double y) {
    const double floor = 0.0008 * Fbm2(seed + 31, x, y, 0.5, 3);
    return floor + board(x, y) + rock_height(x, y);
  };
  f.albedo = [=](double x, double y, double mw) {
    const double on_rock = SmoothStep(0.0, 0.01, rock_height(x, y));
    if (on_rock >= 1.0) return RockAlbedo(seed, x, y, mw);
    const double on_board = board(x, y) / kBoardThickness;
    Rgb ground = on_board >= 1.0   ? SedimentAlbedo(seed, x, y, mw, 0.0)
                 : on_board <= 0.0 ? FloorAlbedo(seed, x, y, mw)
                                   : Mix(FloorAlbedo(seed, x, y, mw),
                                         SedimentAlbedo(seed, x, y, mw, 0.0), on_board);
    return on_rock > 0 ? Mix(ground, RockAlbedo(seed, x, y, mw), on_rock) : ground;
  };
  return f;
}

HeightField TransectField(std::uint64_t seed) {
  std::vector<Rock> boulders;
  for (int i = 0; i < 28; ++i) {
    const std::uint64_t h = HashInts(seed, 900, i);
    const double radius = 0.15 + 0.45 * HashToUnit(HashInts(h, 1));
    boulders.push_back({0.3 + 9.4 * HashToUnit(HashInts(h, 2)), 0.2 + 2.6 * HashToUnit(HashInts(h, 3)),
                        radius, radius * (0.6 + 0.4 * HashToUnit(HashInts(h, 4))),
                        kPi * HashToUnit(HashInts(h, 5)),
                        radius * (0.5 + 0.3 * HashToUnit(HashInts(h, 6)))});
  }
  const auto boulder_height = [=](double x, double y) {
    double h = 0;
    for (std::size_t i = 0; i < boulders.size(); ++i) {
      h = std::max(h, RockHeight(boulders[i], seed + 100 * (i + 1), x, y));
    }
    return h;
  };
  const auto ripple = [=](double x, double y) {
    const double phase = 2 * kPi * (0.96 * x + 0.28 * y) / 0.12 + 2.5 * Fbm2(seed + 41, x, y, 1.5, 3);
    const double strength = SmoothStep(-0.4, 0.4, Fbm2(seed + 42, x, y, 2.5, 2));
    return strength * std::sin(phase);
  };
  HeightField f;
  f.mesh_spacing_m = 0.02;
  f.height = [=](double x, double y) {
    const double relief = 0.25 * Fbm2(seed + 43, x, y, 4.0, 3);
    const double rugosity = 0.01 * Fbm2(seed + 44, x, y, 0.15, 3);
    return relief + rugosity + 0.015 * ripple(x, y) + boulder_height(x, y);
  };
  f.albedo = [=](double x, double y, double mw) {
    const double on_rock = SmoothStep(0.0, 0.02, boulder_height(x, y));
    Rgb rock{0, 0, 0}, sediment{0, 0, 0};
    if (on_rock > 0) {
      // Green-brown algae on the boulders.
      rock = Mix(RockAlbedo(seed, x, y, mw), {0.20, 0.30, 0.12},
                 0.7 * SmoothStep(0.2, 0.6, BandFbm(seed + 45, x, y, 0.3, 0.01, mw)));
    }
    if (on_rock < 1) sediment = SedimentAlbedo(seed, x, y, mw, 0.5 * (1 - ripple(x, y)));
    return Mix(sediment, rock, on_rock);
  };
  return f;
}

HeightField PlaneField(std::uint64_t seed) {
  HeightField f;
  f.mesh_spacing_m = 0.05;
  f.height = [](double, double) { return 0.0; };
  f.albedo = [=](double x, double y, double mw) { return RockAlbedo(seed, x, y, mw); };
  return f;
}

// The left camera looks straight down: camera x along world +y, camera y along world +x, camera
// z along world -z. `roll`, `pitch`, `yaw` (radians) turn it about camera x, y, z.
Rigid3d DownLooking(const Eigen::Vector3d& left_centre, double roll, double pitch, double yaw) {
  Eigen::Matrix3d world_from_cam;
  world_from_cam << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  const Eigen::Matrix3d cam_from_world = (world_from_cam * tilt).transpose();
  return {Eigen::Quaterniond(cam_from_world), -(cam_from_world * left_centre)};
}

// A pose whose rig centre (between the cameras) is at (x, y, z); `heading` 0 looks with image
// rows along +x, pi along -x.
Rigid3d RigPose(double x, double y, double z, double heading, double roll, double pitch,
                double yaw, double baseline) {
  // The right camera sits at +baseline along camera x; put the rig centre on the survey line.
  const Eigen::Vector3d centre(x, y, z);
  const Rigid3d at_centre = DownLooking(centre, roll, pitch, heading + yaw);
  const Eigen::Vector3d cam_x_world = at_centre.rotation.conjugate() * Eigen::Vector3d::UnitX();
  return DownLooking(centre - 0.5 * baseline * cam_x_world, roll, pitch, heading + yaw);
}

double Smooth(std::uint64_t seed, double t) { return GradientNoise2(seed, t, 0.37); }

std::vector<Rigid3d> Trajectory(const SceneSpec& spec) {
  const int n = spec.frames;
  const double b = spec.baseline_m;
  std::vector<Rigid3d> poses;
  const auto fraction = [&](int i) { return n == 1 ? 0.5 : static_cast<double>(i) / (n - 1); };
  if (spec.name == "tank") {
    const double deg = kPi / 180;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t s = spec.seed * 31 + 5;
      const double x = -0.30 + 2.74 * fraction(i);
      const double jitter = 0.002 * HashToGaussian(HashInts(s, i, 1), HashInts(s, i, 2));
      poses.push_back(RigPose(x, 0.61 + jitter, 0.02 + NominalAltitudeM("tank"), 0.0,
                              0.3 * deg * HashToGaussian(HashInts(s, i, 3), HashInts(s, i, 4)),
                              0.3 * deg * HashToGaussian(HashInts(s, i, 5), HashInts(s, i, 6)),
                              0.3 * deg * HashToGaussian(HashInts(s, i, 7), HashInts(s, i, 8)),
                              b));
    }
  } else if (spec.name == "transect") {
    const double deg = kPi / 180;
    const int first_leg = (n + 1) / 2;
    for (int i = 0; i < n; ++i) {
      const bool back = i >= first_leg;
      const int k = back ? i - first_leg : i;
      const int leg_frames = back ? n - first_leg : first_leg;
      const double f = leg_frames <= 1 ? 0.5 : static_cast<double>(k) / (leg_frames - 1);
      const double x = back ? 9.5 - 9.0 * f : 0.5 + 9.0 * f;
      const double y = back ? 2.2 : 0.8;
      const double t = 0.15 * i;
      const std::uint64_t s = spec.seed * 37 + 11;
      poses.push_back(RigPose(x, y + 0.05 * Smooth(s + 1, t),
                              NominalAltitudeM("transect") + 0.35 * Smooth(s + 2, t),
                              back ? kPi : 0.0, 2.0 * deg * Smooth(s + 3, t),
                              2.0 * deg * Smooth(s + 4, t), 3.0 * deg * Smooth(s + 5, t), b));
    }
  } else {  // plane
    for (int i = 0; i < n; ++i) {
      poses.push_back(RigPose(0.7 + 0.6 * fraction(i), 1.0, NominalAltitudeM("plane"), 0.0, 0.0,
                              0.0, 0.0, b));
    }
  }
  return poses;
}

// Where the cameras can see: the union of every frame's footprint on z = 0, with a margin.
Box Footprint(const SceneSpec& spec, const std::vector<Rigid3d>& poses) {
  Box box{1e9, 1e9, -1e9, -1e9};
  for (const auto& rig_from_world : poses) {
    const Eigen::Vector3d centre = rig_from_world.Inverse().translation;
    const double reach = std::max(centre.z(), 0.1) * std::max(spec.footprint_tan_x,
                                                              spec.footprint_tan_y) * 1.15 +
                         spec.baseline_m + 0.05;
    box.x0 = std::min(box.x0, centre.x() - reach);
    box.x1 = std::max(box.x1, centre.x() + reach);
    box.y0 = std::min(box.y0, centre.y() - reach);
    box.y1 = std::max(box.y1, centre.y() + reach);
  }
  return box;
}

TriangleMesh MeshHeightField(const HeightField& field, const Box& box, const AlbedoMap& albedo) {
  const double s = field.mesh_spacing_m;
  const int nx = static_cast<int>(std::ceil((box.x1 - box.x0) / s)) + 1;
  const int ny = static_cast<int>(std::ceil((box.y1 - box.y0) / s)) + 1;
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = box.x0 + i * s, y = box.y0 + j * s;
      const double h = field.height(x, y);
      mesh.vertices.push_back(Eigen::Vector3f(float(x), float(y), float(h)).cast<double>());
      // Normal from central differences of the height.
      const double e = 0.5 * s;
      const double dx = (field.height(x + e, y) - field.height(x - e, y)) / (2 * e);
      const double dy = (field.height(x, y + e) - field.height(x, y - e)) / (2 * e);
      mesh.normals.push_back(Eigen::Vector3f(-dx, -dy, 1).normalized());
      const Rgb a = albedo.At(x, y);
      mesh.colours.emplace_back(a[0], a[1], a[2]);
    }
  }
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int v00 = j * nx + i, v10 = v00 + 1, v01 = v00 + nx, v11 = v01 + 1;
      // Counter-clockwise seen from above: normals point up (+z).
      mesh.faces.emplace_back(v00, v10, v11);
      mesh.faces.emplace_back(v00, v11, v01);
    }
  }
  return mesh;
}

}  // namespace

AlbedoMap::AlbedoMap(double x0, double y0, double texel_m, int nx, int ny)
    : x0_(x0), y0_(y0), texel_m_(texel_m), nx_(nx), ny_(ny),
      data_(static_cast<std::size_t>(nx) * ny * 3, 0.0f) {}

// Stored with y fastest: the cameras' image rows run along world y, so a row of pixels reads
// neighbouring texels.
void AlbedoMap::Set(int i, int j, const Rgb& v) {
  float* p = &data_[(static_cast<std::size_t>(i) * ny_ + j) * 3];
  for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(v[c]);
}

Rgb AlbedoMap::At(double x, double y) const {
  const double u = std::clamp((x - x0_) / texel_m_, 0.0, nx_ - 1.000001);
  const double v = std::clamp((y - y0_) / texel_m_, 0.0, ny_ - 1.000001);
  const int i = static_cast<int>(u), j = static_cast<int>(v);
  const double fu = u - i, fv = v - j;
  const float* p00 = &data_[(static_cast<std::size_t>(i) * ny_ + j) * 3];
  const float* p01 = p00 + 3;
  const float* p10 = p00 + 3 * static_cast<std::size_t>(ny_);
  const float* p11 = p10 + 3;
  Rgb out;
  for (int c = 0; c < 3; ++c) {
    out[c] = (1 - fv) * ((1 - fu) * p00[c] + fu * p10[c]) + fv * ((1 - fu) * p01[c] + fu * p11[c]);
  }
  return out;
}

std::vector<std::string> SceneNames() { return {"tank", "transect", "plane"}; }

double NominalAltitudeM(const std::string& scene) {
  if (scene == "transect") return 2.5;
  if (scene == "plane") return 1.2;
  return 1.6;
}

Scene MakeScene(const SceneSpec& spec) {
  HeightField field;
  if (spec.name == "tank") {
    field = TankField(spec.seed);
  } else if (spec.name == "transect") {
    field = TransectField(spec.seed);
  } else if (spec.name == "plane") {
    field = PlaneField(spec.seed);
  } else {
    throw BadInput("--scene '" + spec.name + "' is unknown; the scenes are tank, transect, plane");
  }
  if (spec.frames < 1) throw BadInput("--frames must be at least 1, got " + std::to_string(spec.frames));
  if (!(spec.texel_m > 0)) throw BadInput("the albedo texel size must be positive");

  Scene scene;
  scene.name = spec.name;
  scene.rig_from_world = Trajectory(spec);
  Box box = Footprint(spec, scene.rig_from_world);
  if (spec.name == "plane") box = {0.0, 0.0, 2.0, 2.0};  // the board ends at its edges

  const int nx = static_cast<int>(std::ceil((box.x1 - box.x0) / spec.texel_m)) + 2;
  const int ny = static_cast<int>(std::ceil((box.y1 - box.y0) / spec.texel_m)) + 2;
  scene.albedo = AlbedoMap(box.x0, box.y0, spec.texel_m, nx, ny);
  const double min_wavelength = 2.0 * spec.texel_m;
  tbb::parallel_for(0, ny, [&](int j) {
    for (int i = 0; i < nx; ++i) {
      scene.albedo.Set(i, j, field.albedo(box.x0 + i * spec.texel_m, box.y0 + j * spec.texel_m,
                                          min_wavelength));
    }
  });
  scene.mesh = MeshHeightField(field, box, scene.albedo);
  return scene;
}

}  // namespace benthic
