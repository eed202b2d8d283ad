// Scale bars: where they go, how they look, who sees them (synth/scale_bars.h). The two files'
// text is in scale_bars_yaml.cc.
#include "benthic/synth/scale_bars.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "benthic/camera/field_of_view.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/synth/noise.h"

namespace benthic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGridStepM = 0.05;       // between candidate bar centres
constexpr double kMaxSlopeDeg = 20;       // of the surface under an end
constexpr double kClearanceM = 0.05;      // between two bars' targets, beyond their radii
constexpr double kSeenToleranceM = 1e-3;  // a camera ray reaching this close to the end sees it
constexpr double kWellSeen = 0.75;       // of the most views of a candidate's ends
constexpr double kBodyStepM = 0.004;      // between the checks of the surface under a bar
constexpr double kDark = 0.04, kWhite = 0.85;  // the bar's and the targets' reflectance

// A bar's size by scene: about 0.5-1 m, the targets a few pixels across at the survey altitude.
struct BarLook {
  double length_m, width_m, radius_m;
};
BarLook LookFor(const std::string& scene) {
  if (scene == "transect") return {1.0, 0.04, 0.06};
  if (scene == "plane") return {0.5, 0.02, 0.025};
  return {0.6, 0.02, 0.03};  // tank
}

// One view of the survey: the true camera at its pose.
struct View {
  const Camera* camera;
  const FieldOfView* fov;
  Rigid3d cam_from_world;
  Eigen::Vector3d centre;
  std::string name;
};

struct Views {
  FieldOfView left, right;
  std::vector<View> all;
  explicit Views(const SurveyViews& survey) : left(survey.truth.left), right(survey.truth.right) {
    for (std::size_t i = 0; i < survey.rig_from_world.size(); ++i) {
      for (int side = 0; side < 2; ++side) {
        const Rigid3d cam_from_world = side == 0 ? survey.rig_from_world[i]
                                                 : survey.truth.right_from_left * survey.rig_from_world[i];
        all.push_back({side == 0 ? &survey.truth.left : &survey.truth.right,
                       side == 0 ? &left : &right, cam_from_world, cam_from_world.Inverse().translation,
                       std::string(side == 0 ? "left/" : "right/") +
                           SurveyFrameName(static_cast<int>(i), survey.extension)});
      }
    }
  }
};

// The end's pixel when the target lies whole inside the view's image (its centre at least the
// target's radius in pixels from the border).
std::optional<Eigen::Vector2d> InImage(const View& view, const Eigen::Vector3d& end, double radius_m) {
  const Eigen::Vector3d in_camera = view.cam_from_world * end;
  Eigen::Vector2d pixel;
  if (!view.fov->Contains(in_camera, &pixel)) return std::nullopt;
  const double margin = radius_m * view.camera->Fx() / in_camera.z();
  if (pixel.x() < margin || pixel.y() < margin || pixel.x() > view.camera->width - margin ||
      pixel.y() > view.camera->height - margin) {
    return std::nullopt;
  }
  return pixel;
}

// True when the renderer's ray from the camera centre towards the end first meets the surface
// at the end.
bool Unoccluded(const Renderer& renderer, const View& view, const Eigen::Vector3d& end) {
  const Eigen::Vector3d to_end = end - view.centre;
  const double distance = to_end.norm();
  const std::optional<SurfaceHit> hit = renderer.Cast(view.centre, to_end / distance);
  return hit && std::abs(hit->distance - distance) < kSeenToleranceM;
}

// The surface under (x, y), from straight above.
std::optional<SurfaceHit> SurfaceAt(const Renderer& renderer, double top, const Eigen::Vector2d& xy) {
  return renderer.Cast({xy.x(), xy.y(), top}, {0, 0, -1});
}

int ViewsHolding(const Views& views, const Eigen::Vector3d& end, double radius_m) {
  int count = 0;
  for (const View& view : views.all) count += InImage(view, end, radius_m) ? 1 : 0;
  return count;
}

int ViewsSeeing(const Renderer& renderer, const Views& views, const Eigen::Vector3d& end,
                double radius_m) {
  int count = 0;
  for (const View& view : views.all) {
    count += InImage(view, end, radius_m) && Unoccluded(renderer, view, end) ? 1 : 0;
  }
  return count;
}

double SegmentDistance(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                       const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  const auto to_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s0,
                             const Eigen::Vector2d& s1) {
    const Eigen::Vector2d d = s1 - s0;
    const double t = std::clamp((p - s0).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - (s0 + t * d)).norm();
  };
  const auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    const Eigen::Vector2d u = q - p, v = r - p;
    return u.x() * v.y() - u.y() * v.x();
  };
  if (side(a0, a1, b0) * side(a0, a1, b1) < 0 && side(b0, b1, a0) * side(b0, b1, a1) < 0) {
    return 0.0;  // they cross
  }
  return std::min({to_segment(a0, b0, b1), to_segment(a1, b0, b1), to_segment(b0, a0, a1),
                   to_segment(b1, a0, a1)});
}

struct Candidate {
  Eigen::Vector2d a, b;
  std::array<SurfaceHit, 2> ends;
  int score;          // the fewer views of its two ends (field of view only)
  double off_centre;  // from the survey's middle, metres
  double top;         // above the scene: where the rays that find the surface start
};

// Every candidate of one orientation, best first.
std::vector<Candidate> Candidates(const Scene& scene, const Renderer& renderer, const Views& views,
                                  const BarLook& look, double angle) {
  Eigen::Vector3d lo = scene.mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : scene.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  Eigen::Vector2d middle(0, 0);
  for (const View& view : views.all) middle += view.centre.head<2>() / views.all.size();
  const Eigen::Vector2d half = 0.5 * look.length_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  const double margin = 0.5 * look.length_m + look.radius_m + kGridStepM;
  std::vector<Candidate> out;
  for (double x = lo.x() + margin; x <= hi.x() - margin; x += kGridStepM) {
    for (double y = lo.y() + margin; y <= hi.y() - margin; y += kGridStepM) {
      Candidate c{Eigen::Vector2d(x, y) - half, Eigen::Vector2d(x, y) + half, {}, 0, 0, hi.z() + 1};
      const auto a = SurfaceAt(renderer, hi.z() + 1, c.a), b = SurfaceAt(renderer, hi.z() + 1, c.b);
      if (!a || !b) continue;
      c.ends = {*a, *b};
      c.score = std::min(ViewsHolding(views, a->point, look.radius_m),
                         ViewsHolding(views, b->point, look.radius_m));
      c.off_centre = (Eigen::Vector2d(x, y) - middle).norm();
      if (c.score >= 2) out.push_back(c);
    }
  }
  // Near the survey's middle among the well-seen: the views' counts peak towards the image
  // edges (a wide lens's barrel distortion widens its footprint there), where a calibration's
  // distortion error is largest too.
  int best = 0;
  for (const Candidate& c : out) best = std::max(best, c.score);
  std::erase_if(out, [&](const Candidate& c) { return c.score < kWellSeen * best; });
  std::stable_sort(out.begin(), out.end(), [](const Candidate& p, const Candidate& q) {
    return p.off_centre < q.off_centre;
  });
  return out;
}

// The surface under the whole bar slopes gently: it lies flat on the board or seabed rather
// than climbing a rock.
bool LiesFlat(const Candidate& c, const Renderer& renderer, double top) {
  const double min_up = std::cos(kMaxSlopeDeg * kPi / 180);
  const int steps = static_cast<int>(std::ceil((c.b - c.a).norm() / kBodyStepM));
  for (int i = 0; i <= steps; ++i) {
    const auto hit = SurfaceAt(renderer, top, c.a + (c.b - c.a) * (static_cast<double>(i) / steps));
    if (!hit || std::abs(hit->normal.z()) < min_up) return false;
  }
  return true;
}

bool Acceptable(const Candidate& c, const Renderer& renderer, const Views& views,
                const BarLook& look, const std::vector<SynthScaleBar>& placed) {
  if (!LiesFlat(c, renderer, c.top)) return false;
  for (const SynthScaleBar& bar : placed) {
    if (SegmentDistance(c.a, c.b, bar.ends[0].head<2>(), bar.ends[1].head<2>()) <
        look.radius_m + bar.target_radius_m + kClearanceM) {
      return false;
    }
  }
  for (const SurfaceHit& end : c.ends) {
    if (ViewsSeeing(renderer, views, end.point, look.radius_m) < 2) return false;
  }
  return true;
}

}  // namespace

std::string SurveyFrameName(int frame, const std::string& extension) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04d%s", frame, extension.c_str());
  return name;
}

std::vector<SynthScaleBar> PlaceScaleBars(const Scene& scene, const Renderer& renderer,
                                          const SurveyViews& survey, int count) {
  const Views views(survey);
  const BarLook look = LookFor(scene.name);
  const double angles[4] = {0, 0.5 * kPi, 0.25 * kPi, 0.75 * kPi};
  std::vector<SynthScaleBar> bars;
  for (int k = 0; k < count; ++k) {
    bool found = false;
    for (const Candidate& c : Candidates(scene, renderer, views, look, angles[k % 4])) {
      if (!Acceptable(c, renderer, views, look, bars)) continue;
      SynthScaleBar bar;
      bar.id = k + 1;
      bar.ends = {c.ends[0].point, c.ends[1].point};
      bar.length_m = (bar.ends[1] - bar.ends[0]).norm();
      bar.width_m = look.width_m;
      bar.target_radius_m = look.radius_m;
      bars.push_back(bar);
      found = true;
      break;
    }
    if (!found) {
      throw BadInput(fmt::format("--scale-bars {}: only {} bar(s) of {:g} m fit where the survey "
                                 "sees them (each end seen twice, apart from the others): ask "
                                 "for fewer", count, k, look.length_m));
    }
  }
  return bars;
}

namespace {

// How much of a texel at signed distance `d` (metres, negative inside) an edge covers.
double Cover(double d, double texel) { return std::clamp(0.5 - d / texel, 0.0, 1.0); }

// The reflectance a bar gives the texel at (u, v) (along the bar from its first end, across it)
// over `ground`.
double BarValue(const SynthScaleBar& bar, double u, double v, double texel, double ground) {
  const double length = (bar.ends[1] - bar.ends[0]).head<2>().norm();
  const double strip = Cover(std::max({std::abs(v) - 0.5 * bar.width_m, -u, u - length}), texel);
  double value = ground + (kDark - ground) * strip;
  for (const double at : {0.0, length}) {
    const double du = u - at, r = std::hypot(du, v);
    const double disc = Cover(r - bar.target_radius_m, texel);
    if (disc <= 0) continue;
    const double quadrant = 0.5 + 0.5 * std::clamp(du / texel, -1.0, 1.0) * std::clamp(v / texel, -1.0, 1.0);
    value += (kDark + (kWhite - kDark) * quadrant - value) * disc;
  }
  return value;
}

}  // namespace

void PaintScaleBars(const std::vector<SynthScaleBar>& bars, Scene* scene) {
  AlbedoMap& albedo = scene->albedo;
  const double texel = albedo.TexelM();
  for (const SynthScaleBar& bar : bars) {
    const Eigen::Vector2d a = bar.ends[0].head<2>(), b = bar.ends[1].head<2>();
    const Eigen::Vector2d along = (b - a).normalized(), across(-along.y(), along.x());
    const double reach = std::max(bar.target_radius_m, 0.5 * bar.width_m) + 2 * texel;
    const Eigen::Vector2d lo = a.cwiseMin(b).array() - reach, hi = a.cwiseMax(b).array() + reach;
    const auto paint = [&](const Eigen::Vector2d& xy, const Rgb& ground) {
      const Eigen::Vector2d d = xy - a;
      Rgb out;
      for (int ch = 0; ch < 3; ++ch) {
        out[ch] = BarValue(bar, d.dot(along), d.dot(across), texel, ground[ch]);
      }
      return out;
    };
    const int i0 = std::max(0, static_cast<int>(std::floor((lo.x() - albedo.X0()) / texel)));
    const int i1 = std::min(albedo.Nx() - 1, static_cast<int>(std::ceil((hi.x() - albedo.X0()) / texel)));
    const int j0 = std::max(0, static_cast<int>(std::floor((lo.y() - albedo.Y0()) / texel)));
    const int j1 = std::min(albedo.Ny() - 1, static_cast<int>(std::ceil((hi.y() - albedo.Y0()) / texel)));
    for (int i = i0; i <= i1; ++i) {
      for (int j = j0; j <= j1; ++j) {
        const Eigen::Vector2d xy(albedo.X0() + i * texel, albedo.Y0() + j * texel);
        albedo.Set(i, j, paint(xy, albedo.At(xy.x(), xy.y())));
      }
    }
    TriangleMesh& mesh = scene->mesh;
    for (std::size_t v = 0; v < mesh.vertices.size() && mesh.HasColour(); ++v) {
      const Eigen::Vector2d xy = mesh.vertices[v].head<2>();
      if ((xy.array() < lo.array()).any() || (xy.array() > hi.array()).any()) continue;
      const Rgb c = albedo.At(xy.x(), xy.y());
      mesh.colours[v] = Eigen::Vector3d(c[0], c[1], c[2]).cast<float>();
    }
  }
}

ScaleBarObservations ObserveScaleBars(const std::vector<SynthScaleBar>& bars,
                                      const Renderer& renderer, const SurveyViews& survey,
                                      double noise_px, std::uint64_t seed) {
  const Views views(survey);
  ScaleBarObservations out(bars.size());
  for (std::size_t k = 0; k < bars.size(); ++k) {
    for (int e = 0; e < 2; ++e) {
      for (std::size_t v = 0; v < views.all.size(); ++v) {
        const View& view = views.all[v];
        const std::optional<Eigen::Vector2d> pixel =
            InImage(view, bars[k].ends[e], bars[k].target_radius_m);
        if (!pixel || !Unoccluded(renderer, view, bars[k].ends[e])) continue;
        Eigen::Vector2d noise(0, 0);
        if (noise_px > 0) {
          const auto h = [&](int which) { return HashInts(seed, 9100 + which, k, e, v); };
          noise = noise_px * Eigen::Vector2d(HashToGaussian(h(0), h(1)), HashToGaussian(h(2), h(3)));
        }
        out[k][e].push_back({view.name, *pixel + noise});
      }
    }
  }
  return out;
}

}  // namespace benthic
