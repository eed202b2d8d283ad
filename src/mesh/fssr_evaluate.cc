#include "fssr_evaluate.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "fssr_function.h"

namespace benthic {
namespace {

constexpr std::size_t kBlocksPerItem = 64;
// A vertex whose last step moved it by less than this fraction of its edge stops there.
constexpr double kConverged = 1e-2;

// The starts of the runs of `keys` (sorted) that share key >> shift, and the end.
template <typename Key>
std::vector<std::size_t> Runs(std::size_t n, int shift, const Key& key) {
  std::vector<std::size_t> begin;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || (key(i) >> shift) != (key(i - 1) >> shift)) begin.push_back(i);
  }
  begin.push_back(n);
  return begin;
}

// Runs `body(block)` over the blocks in parallel, in items of kBlocksPerItem, with progress.
template <typename Body>
void ForBlocks(std::size_t blocks, ProgressSink& progress, const std::string& step_name, const Body& body) {
  const std::size_t items = (blocks + kBlocksPerItem - 1) / kBlocksPerItem;
  Progress step(progress, "mesh", step_name, items);
  tbb::parallel_for(std::size_t{0}, items, [&](std::size_t item) {
    for (std::size_t k = item * kBlocksPerItem; k < std::min(blocks, (item + 1) * kBlocksPerItem); ++k) body(k);
    step.Advance();
  });
  step.Finish();
}

// One step of regula falsi on [t0, t1] where F(t0) = f0 and F(t1) = f1 have opposite signs:
// the Illinois variant halves the kept end's value when the same end moves twice in a row. While
// an end has only a sign (no sample reaches it: +-kUnreachedSide), bisection.
struct Bracket {
  double t0, t1, f0, f1;
  int last = 0;  // the end moved last: -1 low, 1 high

  double Next() const {
    if (std::min(std::abs(f0), std::abs(f1)) <= kUnreachedSide) return 0.5 * (t0 + t1);
    return t0 + (t1 - t0) * f0 / (f0 - f1);
  }
  void Update(double t, double f) {
    if ((f < 0) == (f0 < 0)) {
      t0 = t, f0 = f;
      if (last == -1) f1 /= 2;
      last = -1;
    } else {
      t1 = t, f1 = f;
      if (last == 1) f0 /= 2;
      last = 1;
    }
  }
};

// The t in [0, 1] where F vanishes on the edge from pa (value fa) to pb (fb), after up to `steps`
// evaluations; `last` is F where it was last evaluated.
double Refine(const FssrCandidates& candidates, const Eigen::Vector3f& pa, const Eigen::Vector3f& pb,
              float fa, float fb, int steps, FssrValue& last) {
  Bracket bracket{0, 1, fa, fb};
  double t = bracket.Next();
  for (int step = 0; step < steps; ++step) {
    last = EvaluateFssrAt(candidates, pa + static_cast<float>(t) * (pb - pa), true);
    if (last.value == 0) break;
    bracket.Update(t, last.value);
    const double next = bracket.Next();
    const bool converged = std::abs(next - t) < kConverged;
    t = next;
    if (converged) break;
  }
  return t;
}

}  // namespace

FssrField EvaluateFssr(const LinearOctree& octree, const FssrSamples& samples,
                       ProgressSink& progress) {
  const std::size_t n = octree.corners.size();
  FssrField field;
  field.values.resize(n);
  field.weights.resize(n);
  if (!samples.colours.empty()) field.colours.resize(n);
  const int block_level = std::max(0, octree.depth - 2);
  const int shift = 3 * (octree.depth - block_level);
  const std::vector<std::size_t> begin = Runs(n, shift, [&](std::size_t i) { return octree.corners[i]; });
  const SampleBuckets buckets(samples);
  const float grid = static_cast<float>(octree.size / (1 << octree.depth));
  const float block = static_cast<float>(octree.NodeSize(block_level));
  ForBlocks(begin.size() - 1, progress, "fssr: implicit function at the octree's corners", [&](std::size_t k) {
    thread_local FssrCandidates candidates;
    const Eigen::Vector3f lo = UnMorton3(octree.corners[begin[k]] >> shift).cast<float>() * block;
    GatherFssrCandidates(samples, buckets, lo, lo + Eigen::Vector3f::Constant(block), candidates);
    for (std::size_t i = begin[k]; i < begin[k + 1]; ++i) {
      const FssrValue v = EvaluateFssrAt(candidates, UnMorton3(octree.corners[i]).cast<float>() * grid);
      field.values[i] = v.value;
      field.weights[i] = v.weight;
      if (!field.colours.empty()) field.colours[i] = v.colour;
    }
  });
  return field;
}

FssrVertexData RefineFssrVertices(const LinearOctree& octree, const FssrSamples& samples,
                                  const FssrField& field, int steps, IsoSurface& surface,
                                  ProgressSink& progress) {
  const std::size_t n = surface.edge_vertices.size();
  FssrVertexData data;
  if (!field.colours.empty()) data.colours.resize(n);
  data.gradients.assign(n, Eigen::Vector3f::Zero());
  data.weights.resize(n);
  // Edge vertices are in the order of their first corner, so blocks of them are local too.
  const int block_level = std::max(0, octree.depth - 2);
  const int shift = 3 * (octree.depth - block_level);
  const std::vector<std::size_t> begin =
      Runs(n, shift, [&](std::size_t i) { return octree.corners[surface.edge_vertices[i].a]; });
  const SampleBuckets buckets(samples);
  const float grid = static_cast<float>(octree.size / (1 << octree.depth));
  auto corner = [&](std::uint32_t c) { return Eigen::Vector3f(UnMorton3(octree.corners[c]).cast<float>() * grid); };
  ForBlocks(begin.size() - 1, progress, "fssr: vertices onto the zero set", [&](std::size_t k) {
    thread_local FssrCandidates candidates;
    Eigen::Vector3f lo = corner(surface.edge_vertices[begin[k]].a), hi = lo;
    for (std::size_t i = begin[k]; i < begin[k + 1]; ++i) {  // b lies above a on one axis
      lo = lo.cwiseMin(corner(surface.edge_vertices[i].a));
      hi = hi.cwiseMax(corner(surface.edge_vertices[i].b));
    }
    GatherFssrCandidates(samples, buckets, lo, hi, candidates);
    for (std::size_t i = begin[k]; i < begin[k + 1]; ++i) {
      IsoSurface::EdgeVertex& v = surface.edge_vertices[i];
      FssrValue last;
      const double t = Refine(candidates, corner(v.a), corner(v.b), field.values[v.a], field.values[v.b], steps, last);
      const bool evaluated = steps > 0;
      v.t = static_cast<float>(t);
      const Eigen::Vector3d a = octree.Position(UnMorton3(octree.corners[v.a]));
      const Eigen::Vector3d b = octree.Position(UnMorton3(octree.corners[v.b]));
      surface.positions[i] = (1 - static_cast<double>(v.t)) * a + static_cast<double>(v.t) * b;
      if (evaluated) {  // F's confidence, gradient and colour where it was last evaluated
        data.weights[i] = last.weight;
        data.gradients[i] = last.gradient;
        if (!data.colours.empty()) data.colours[i] = last.colour;
        continue;
      }
      data.weights[i] = std::min(field.weights[v.a], field.weights[v.b]);
      if (!data.colours.empty()) data.colours[i] = (1 - v.t) * field.colours[v.a] + v.t * field.colours[v.b];
    }
  });
  for (std::size_t k = 0; k < surface.CentroidCount(); ++k) {  // centroids follow their loops
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const std::uint32_t from = surface.centroid_offsets[k], to = surface.centroid_offsets[k + 1];
    for (std::uint32_t m = from; m < to; ++m) sum += surface.positions[surface.centroid_members[m]];
    surface.positions[n + k] = sum / static_cast<double>(to - from);
  }
  return data;
}

}  // namespace benthic
