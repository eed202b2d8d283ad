#pragma once
// PatchMatch's matching cost (mvs-internal). A plane's cost at a reference pixel is, per source
// view, 1 - NCC between the reference window and the source window the plane's homography maps
// it to (bilinear samples), both weighted by the reference window's bilateral weights
// (spatial distance and grey-value difference to the centre pixel); the plane's cost is the mean
// of its best `top_views` view costs among the views that see the window's centre (in front of
// the source camera, inside its image); kNoCost when none does. The geometric pass adds, per view,
// geometric_weight times the forward-backward reprojection error through the source's depth
// map, truncated at geometric_max_error.
//
// Inner loop: per view and plane, the window's source positions (one pass over contiguous
// float arrays), their bilinear samples, then the weighted sums, each a plain loop that the
// compiler vectorises.
#include <Eigen/Core>
#include <vector>

#include "benthic/mvs/patchmatch.h"
#include "pm_pyramid.h"
#include "pm_views.h"

namespace benthic::pm {

inline constexpr int kMaxWindowRadius = 10;
inline constexpr int kMaxSamples = 448;  // (2 kMaxWindowRadius + 1)^2 = 441, padded to 8
inline constexpr float kNoCost = 2;  // no view, or no texture: worse than any NCC cost
inline constexpr int kMaxViews = 32;

// The reference side of the NCC at one pixel: weights normalised to sum 1, and those weights
// times the grey value's difference to the weighted mean.
struct RefWindow {
  int x = 0, y = 0;
  bool textured = false;  // false: the weighted variance is too small for an NCC
  float variance = 0;
  alignas(32) float weight[kMaxSamples];
  alignas(32) float centred[kMaxSamples];
};

// Some of the source views, by index.
struct ViewSet {
  int count = 0;
  int index[kMaxViews];
};

class PlaneCost {
 public:
  // `level`'s sources with src_from_ref poses (same order); `source_maps` empty for the
  // photometric cost, else one (possibly null) map per source for the geometric term.
  PlaneCost(const Level& level, const std::vector<Rigid3d>& src_from_ref,
            const PatchMatchOptions& options, const std::vector<const DepthMap*>& source_maps);

  const Pinhole& Camera() const { return camera_; }
  int Width() const { return reference_->width; }
  int Height() const { return reference_->height; }

  // The reference window of pixel (x, y).
  void Prepare(int x, int y, RefWindow* window) const;
  // The cost of the plane (depth at the window's pixel, normal) there; kNoCost without texture.
  // A plane that cannot cost less than `bound` may stop early and return `bound` (the views
  // still to come can only lower the cost so far by so much).
  float Evaluate(const RefWindow& window, float depth, const Eigen::Vector3f& normal,
                 float bound = kNoCost) const;
  // Evaluate's cost without a bound, and the views it averages (the plane's best ones) in `best`.
  float EvaluateAll(const RefWindow& window, float depth, const Eigen::Vector3f& normal,
                    ViewSet* best) const;
  // The mean cost over `views` alone, a view there that does not see the plane counting kNoCost:
  // never below the plane's cost, so a candidate that beats a plane on the plane's best views
  // beats it. May stop early and return `bound`, like Evaluate.
  float EvaluateOn(const RefWindow& window, float depth, const Eigen::Vector3f& normal,
                   const ViewSet& views, float bound) const;

 private:
  void MakeWindow(const PatchMatchOptions& options);  // the samples and their weights
  float ViewCost(const RefWindow& window, int view, float depth,
                 const Eigen::Vector3f& normal) const;
  float Ncc(const RefWindow& window, const BilinearTable& image, const float* centre,
            const float* step_x, const float* step_y) const;
  float ReprojectionError(const RefWindow& window, const SourceTerms& view,
                          const float* centre) const;

  const GreyImage* reference_;
  Pinhole camera_;
  std::vector<SourceTerms> views_;
  std::vector<BilinearTable> tables_;  // per view
  int count_ = 0;                           // samples per window
  std::vector<int> offset_x_, offset_y_;    // per sample
  std::vector<float> step_x_, step_y_;      // the same, as floats
  std::vector<float> spatial_;              // the spatial half of the bilateral weight
  static constexpr int kColourSteps = 4096;
  float colour_weight_[kColourSteps + 1];   // exp(-d^2 / (2 sigma_colour^2)) at d^2 = i / steps
  int top_views_;
  bool geometric_;
  float geometric_weight_, geometric_max_error_;
};

}  // namespace benthic::pm
