#include "fssr_function.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace benthic {
namespace {

constexpr float kInvTwoPi = 0.15915494309189535f;

// Where samples of very different scales overlap, the coarse ones would blur the fine ones:
// their basis functions are much flatter, so they hardly move the zero set, but they widen it.
// So a level's weights are faded by 1 - W / kFineEnough (at least 0), W the (faded) weight of
// the samples two or more levels (at least four times) finer at that point: where fine samples
// define the surface the coarse ones drop out, where the fine ones thin out the coarse ones fill
// in, and F stays continuous. The confidence never falls below the smaller of kFineEnough and
// the coarse samples' own weight there.
constexpr double kFineEnough = 4.0;

void Clear(FssrCandidates& c) {
  for (auto* v : {&c.x, &c.y, &c.z, &c.nx, &c.ny, &c.nz, &c.inv_scale, &c.confidence, &c.basis,
                  &c.r, &c.g, &c.b}) {
    v->clear();
  }
  c.group_begin.assign(1, 0);
  c.group_level.clear();
}

// The basis factor is 1 / (2 pi s^3): the basis function u exp(-d^2 / 2) times it (u, d in
// scales) is x exp(-|x|^2 / 2 s^2) / (2 pi s^4), the paper's normalisation.
void Add(const FssrSamples& s, std::size_t i, FssrCandidates& c) {
  c.x.push_back(s.positions[i].x());
  c.y.push_back(s.positions[i].y());
  c.z.push_back(s.positions[i].z());
  c.nx.push_back(s.normals[i].x());
  c.ny.push_back(s.normals[i].y());
  c.nz.push_back(s.normals[i].z());
  const float inv = 1.0f / s.scales[i];
  c.inv_scale.push_back(inv);
  c.confidence.push_back(s.confidences[i]);
  c.basis.push_back(inv * inv * inv * kInvTwoPi);
  if (c.colours) {
    c.r.push_back(s.colours[i].x());
    c.g.push_back(s.colours[i].y());
    c.b.push_back(s.colours[i].z());
  }
}

struct Sums {
  double w = 0, fw = 0, cw = 0;  // sum of weights, of weight x basis, of colour weights
  double r = 0, g = 0, b = 0;    // sums of colour weight x colour
  Eigen::Vector3d dw = Eigen::Vector3d::Zero();   // sum of the weights' gradients
  Eigen::Vector3d dfw = Eigen::Vector3d::Zero();  // sum of the gradients of weight x basis

  void operator+=(const Sums& o) {
    w += o.w, fw += o.fw, cw += o.cw, r += o.r, g += o.g, b += o.b;
    dw += o.dw, dfw += o.dfw;
  }
  void Scale(double k) {
    w *= k, fw *= k, cw *= k, r *= k, g *= k, b *= k;
    dw *= k, dfw *= k;
  }
};

// One candidate i at p, d2 its squared distance in scales (below 18). In a sample's frame (u
// along its normal, rho across it, both in scales) the weight is wx(u) wyz(rho) times the
// sample's confidence: wx = (1 + u/3)^2 behind the sample (u < 0), 1 - u^2/3 + 2u^3/27 in front,
// wyz = 1 - rho^2/3 + 2 rho^3/27, zero from 3 on. The colour weight is the weight times the
// basis function's Gaussian.
template <bool kGradient>
void AddCandidate(const FssrCandidates& c, std::size_t i, const Eigen::Vector3f& p, float d2, Sums& s) {
  const float dx = p.x() - c.x[i], dy = p.y() - c.y[i], dz = p.z() - c.z[i];
  const float is = c.inv_scale[i];
  const float u = (c.nx[i] * dx + c.ny[i] * dy + c.nz[i] * dz) * is;
  const float rho2 = std::max(d2 - u * u, 0.0f);
  if (u <= -3.0f || u >= 3.0f || rho2 >= 9.0f) return;
  const float rho = std::sqrt(rho2);
  const float wx = u < 0 ? (1 + u / 3) * (1 + u / 3) : 1 - u * u / 3 + 2 * u * u * u / 27;
  const float wyz = 1 - rho2 / 3 + 2 * rho2 * rho / 27;
  const float w = c.confidence[i] * wx * wyz;
  const float gauss = std::exp(-0.5f * d2);
  const float f = u * gauss * c.basis[i];
  s.w += w;
  s.fw += w * f;
  if constexpr (kGradient) {  // in world units: grad u = n / s, grad of d^2 / 2 = d / s^2
    const Eigen::Vector3f n(c.nx[i], c.ny[i], c.nz[i]), d(dx, dy, dz);
    const Eigen::Vector3f across = (d - (u / is) * n) * (is * is);  // grad of rho^2 / 2
    const float dwx = u < 0 ? 2.0f / 3 * (1 + u / 3) : -2 * u / 3 + 2 * u * u / 9;
    const float dwyz = -2.0f / 3 + 2 * rho / 9;  // d wyz / d(rho^2 / 2)
    const Eigen::Vector3f dw = c.confidence[i] * (dwx * wyz * is * n + wx * dwyz * across);
    const Eigen::Vector3f df = c.basis[i] * gauss * (is * n - u * (is * is) * d);
    s.dw += dw.cast<double>();
    s.dfw += (dw * f + w * df).cast<double>();
  }
  if (c.colours) {
    const float cw = w * gauss;
    s.cw += cw;
    s.r += cw * c.r[i];
    s.g += cw * c.g[i];
    s.b += cw * c.b[i];
  }
}

// One level's candidates [begin, end) at p: the squared distances of a run of candidates first
// (a loop the compiler vectorises), then the few within the support's ball (3 sqrt 2 scales).
template <bool kGradient>
Sums SumGroup(const FssrCandidates& c, std::size_t begin, std::size_t end, const Eigen::Vector3f& p) {
  constexpr std::size_t kRun = 64;
  Sums s;
  float d2[kRun];
  const float* __restrict x = c.x.data();
  const float* __restrict y = c.y.data();
  const float* __restrict z = c.z.data();
  const float* __restrict is = c.inv_scale.data();
  for (std::size_t base = begin; base < end; base += kRun) {
    const std::size_t n = std::min(kRun, end - base);
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = base + j;
      const float dx = p.x() - x[i], dy = p.y() - y[i], dz = p.z() - z[i];
      d2[j] = (dx * dx + dy * dy + dz * dz) * (is[i] * is[i]);
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (d2[j] < 18.0f) AddCandidate<kGradient>(c, base + j, p, d2[j], s);
    }
  }
  return s;
}

// Where no sample reaches p: kUnreachedSide on the side of the nearest candidate's tangent plane
// that p lies on (negative behind it), 0 without candidates.
float NearestSampleSide(const FssrCandidates& c, const Eigen::Vector3f& p) {
  float best = std::numeric_limits<float>::infinity(), side = 0;
  for (std::size_t i = 0; i < c.Size(); ++i) {
    const float dx = p.x() - c.x[i], dy = p.y() - c.y[i], dz = p.z() - c.z[i];
    const float d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= best) continue;
    best = d2;
    side = c.nx[i] * dx + c.ny[i] * dy + c.nz[i] * dz < 0 ? -kUnreachedSide : kUnreachedSide;
  }
  return side;
}

}  // namespace

void GatherFssrCandidates(const FssrSamples& s, const SampleBuckets& buckets,
                          const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                          FssrCandidates& c) {
  c.colours = !s.colours.empty();
  Clear(c);
  for (int level = kMaxOctreeLevel; level >= 0; --level) {
    if (!s.HasLevel(level)) continue;
    const float margin = static_cast<float>(kFssrReach) * s.max_scale[level];
    const int bucket_level = SampleBuckets::BucketLevel(level), cells = 1 << bucket_level;
    const float bucket = static_cast<float>(s.size / cells);
    Eigen::Vector3i from, to;
    for (int d = 0; d < 3; ++d) {
      from[d] = std::clamp(static_cast<int>(std::floor((lo[d] - margin) / bucket)), 0, cells - 1);
      to[d] = std::clamp(static_cast<int>(std::floor((hi[d] + margin) / bucket)), 0, cells - 1);
    }
    Eigen::Vector3i cell;
    for (cell.z() = from.z(); cell.z() <= to.z(); ++cell.z()) {
      for (cell.y() = from.y(); cell.y() <= to.y(); ++cell.y()) {
        for (cell.x() = from.x(); cell.x() <= to.x(); ++cell.x()) {
          std::size_t begin, end;
          buckets.Find(level, cell, begin, end);
          for (std::size_t i = begin; i < end; ++i) {
            const float reach = static_cast<float>(kFssrReach) * s.scales[i];
            const Eigen::Vector3f& p = s.positions[i];
            if ((p.array() + reach >= lo.array()).all() && (p.array() - reach <= hi.array()).all()) {
              Add(s, i, c);
            }
          }
        }
      }
    }
    if (c.Size() > c.group_begin.back()) {
      c.group_begin.push_back(c.Size());
      c.group_level.push_back(level);
    }
  }
}

FssrValue EvaluateFssrAt(const FssrCandidates& c, const Eigen::Vector3f& p, bool gradient) {
  Sums all;
  // Levels are summed finest first; `finer` is the faded weight of the levels two or more finer
  // than the one at hand.
  double faded[kMaxOctreeLevel + 1];
  double finer = 0;
  std::size_t next_finer = 0;
  for (std::size_t k = 0; k < c.group_level.size(); ++k) {
    const int level = c.group_level[k];
    for (; next_finer < k && c.group_level[next_finer] >= level + 2; ++next_finer) finer += faded[next_finer];
    const double fade = 1 - finer / kFineEnough;
    if (fade <= 0) break;
    Sums sums = gradient ? SumGroup<true>(c, c.group_begin[k], c.group_begin[k + 1], p)
                         : SumGroup<false>(c, c.group_begin[k], c.group_begin[k + 1], p);
    if (fade < 1) sums.Scale(fade);
    faded[k] = sums.w;
    all += sums;
  }
  FssrValue v;
  v.weight = static_cast<float>(all.w);
  v.value = all.w > 0 ? static_cast<float>(all.fw / all.w) : NearestSampleSide(c, p);
  if (c.colours && all.cw > 0) v.colour = (Eigen::Vector3d(all.r, all.g, all.b) / all.cw).cast<float>();
  if (gradient && all.w > 0) v.gradient = ((all.dfw - (all.fw / all.w) * all.dw) / all.w).cast<float>();
  return v;
}

}  // namespace benthic
