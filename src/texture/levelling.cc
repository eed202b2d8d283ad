// Step 7 of texture.h: global seam levelling and local blending (levelling.h).
#include "benthic/texture/levelling.h"

#include <tbb/parallel_for.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <map>
#include <queue>

#include "benthic/core/error.h"
#include "benthic/texture/observations.h"

namespace benthic {
namespace {

constexpr double kSmoothWeight = 10;
constexpr double kRegulariser = 1e-4;
constexpr double kAlongEdge = 0.25;  // seam samples a quarter of the way along each seam edge

// A colour to sample: `point` of `face` in `view`'s image.
struct Sample {
  int view = -1, face = -1;
  Eigen::Vector3d point;
};

// A seam edge between two patches, each side's face and the patch vertices at its two ends.
struct SeamEdge {
  std::array<int, 2> faces{};
  std::array<std::array<int, 2>, 2> ends{};  // [side][end]: patch vertices
  std::array<int, 2> vertices{};             // the mesh vertices of the two ends
};

int CornerOf(const TriangleMesh& mesh, const Patches& patches, int face, int vertex) {
  for (int k = 0; k < 3; ++k) {
    if (mesh.faces[face][k] == vertex) return patches.corners[3 * static_cast<std::size_t>(face) + k];
  }
  return -1;
}

std::vector<SeamEdge> SeamEdgesBetweenPatches(const TriangleMesh& mesh, const FaceGraph& graph,
                                              const Patches& patches) {
  std::vector<SeamEdge> seams;
  for (int e : patches.seam_edges) {
    const FaceGraph::Edge& edge = graph.edges[e];
    if (patches.face_patch[edge.a] < 0 || patches.face_patch[edge.b] < 0) continue;
    SeamEdge s;
    s.faces = {edge.a, edge.b};
    s.vertices = edge.vertices;
    for (int side = 0; side < 2; ++side) {
      for (int end = 0; end < 2; ++end) {
        s.ends[side][end] = CornerOf(mesh, patches, s.faces[side], edge.vertices[end]);
      }
    }
    seams.push_back(s);
  }
  return seams;
}

// Every sample's colour (no correction), each view's image loaded once.
std::vector<Eigen::Vector3f> SampleColours(const std::vector<Sample>& samples,
                                           const FaceGeometry& geometry,
                                           const std::vector<DenseView>& views,
                                           const ViewImageLoader& load,
                                           const TexelColouring& colouring, ProgressSink& progress) {
  std::map<int, std::vector<int>> by_view;
  for (std::size_t i = 0; i < samples.size(); ++i) by_view[samples[i].view].push_back(static_cast<int>(i));
  std::vector<std::pair<int, std::vector<int>>> work(by_view.begin(), by_view.end());
  std::vector<Eigen::Vector3f> colours(samples.size());
  Progress report(progress, "texture", "seam samples", work.size());
  tbb::parallel_for(std::size_t{0}, work.size(), [&](std::size_t k) {
    const int v = work[k].first;
    const ViewFrame frame(views[v]);
    const RgbImage image = load(views[v]);
    for (int i : work[k].second) {
      colours[i] = SeenColour(v, frame, image, geometry, samples[i].face, samples[i].point, colouring);
    }
    report.Advance();
  });
  report.Finish();
  return colours;
}

// Edges between the patch vertices of each patch (each once).
std::vector<std::pair<int, int>> PatchEdges(const Patches& patches) {
  std::vector<std::pair<int, int>> edges;
  for (std::size_t f = 0; f < patches.face_patch.size(); ++f) {
    if (patches.face_patch[f] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = patches.corners[3 * f + k], b = patches.corners[3 * f + (k + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Pass 1: the least-squares corrections, per channel.
std::vector<Eigen::Vector3f> GlobalCorrections(const Patches& patches,
                                               const std::vector<std::vector<int>>& at_vertex,
                                               const std::vector<Eigen::Vector3f>& f,
                                               const std::vector<std::pair<int, int>>& edges) {
  const std::size_t unknowns = patches.vertices.size();
  using Matrix = Eigen::SparseMatrix<double>;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(unknowns), 3);
  // g_a - g_b = delta with weight w: w (e_a - e_b)(e_a - e_b)^T on the matrix, w delta (e_a - e_b)
  // on the right-hand side.
  const auto difference = [&](int a, int b, double w, const Eigen::Vector3d& delta) {
    t.emplace_back(a, a, w);
    t.emplace_back(b, b, w);
    t.emplace_back(a, b, -w);
    t.emplace_back(b, a, -w);
    rhs.row(a) += w * delta.transpose();
    rhs.row(b) -= w * delta.transpose();
  };
  for (const std::vector<int>& list : at_vertex) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        difference(list[i], list[j], 1, (f[list[j]] - f[list[i]]).cast<double>());
      }
    }
  }
  for (const auto& [a, b] : edges) difference(a, b, kSmoothWeight, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < unknowns; ++i) t.emplace_back(i, i, kRegulariser);
  Matrix m(static_cast<Eigen::Index>(unknowns), static_cast<Eigen::Index>(unknowns));
  m.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Matrix> solver(m);
  Ensure(solver.info() == Eigen::Success, "levelling: the sparse factorisation failed");
  const Eigen::MatrixX3d x = solver.solve(rhs);
  std::vector<Eigen::Vector3f> g(unknowns);
  for (std::size_t i = 0; i < unknowns; ++i) g[i] = x.row(static_cast<Eigen::Index>(i)).cast<float>();
  return g;
}

// Pass 2: each patch vertex within `width` pixels of a seam vertex of its patch takes the
// nearest one's residual, fading linearly (Dijkstra over the patch's edges, lengths in pixels).
std::vector<Eigen::Vector3f> LocalBlend(std::size_t unknowns,
                                        const std::vector<std::pair<int, int>>& edges,
                                        const std::vector<Eigen::Vector2d>& pixels,
                                        const std::map<int, Eigen::Vector3f>& residual,
                                        double width) {
  std::vector<std::vector<std::pair<int, double>>> next(unknowns);
  for (const auto& [a, b] : edges) {
    const double length = (pixels[a] - pixels[b]).norm();
    next[a].emplace_back(b, length);
    next[b].emplace_back(a, length);
  }
  std::vector<double> distance(unknowns, width);
  std::vector<int> source(unknowns, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (const auto& [i, r] : residual) {
    distance[i] = 0;
    source[i] = i;
    queue.push({0.0, i});
  }
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    for (const auto& [j, length] : next[i]) {
      if (d + length < distance[j]) {
        distance[j] = d + length;
        source[j] = source[i];
        queue.push({distance[j], j});
      }
    }
  }
  std::vector<Eigen::Vector3f> h(unknowns, Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < unknowns; ++i) {
    if (source[i] < 0) continue;
    h[i] = residual.at(source[i]) * static_cast<float>(std::max(0.0, 1 - distance[i] / width));
  }
  return h;
}

// The mean distance between the two sides' colours at the seam edges' midpoints.
double SeamStep(const std::vector<SeamEdge>& seams, const std::vector<Eigen::Vector3f>& midpoints,
                const std::vector<Eigen::Vector3f>* offsets) {
  if (seams.empty()) return 0;
  double sum = 0;
  for (std::size_t e = 0; e < seams.size(); ++e) {
    std::array<Eigen::Vector3f, 2> side;
    for (int s = 0; s < 2; ++s) {
      side[s] = midpoints[2 * e + s];
      if (offsets) {
        side[s] += 0.5f * ((*offsets)[seams[e].ends[s][0]] + (*offsets)[seams[e].ends[s][1]]);
      }
      side[s] = side[s].cwiseMax(0.0f).cwiseMin(1.0f);
    }
    sum += (side[0] - side[1]).norm();
  }
  return sum / static_cast<double>(seams.size());
}

// What levelling samples: two per seam edge (its midpoint from each side) first, then each
// seam patch vertex's: the vertex itself and a quarter of the way along each of its seam edges.
struct SeamSamples {
  std::vector<Sample> samples;
  std::vector<int> owner;     // per sample after the midpoints: the patch vertex it averages into
  std::size_t midpoints = 0;  // how many samples are midpoints
};

SeamSamples SamplesOf(const TriangleMesh& mesh, const Patches& patches,
                      const std::vector<SeamEdge>& seams, const std::vector<std::vector<int>>& at_vertex,
                      const std::vector<int>& face_of) {
  SeamSamples out;
  std::vector<Sample>& samples = out.samples;
  std::vector<int>& owner = out.owner;
  const auto view_of = [&](int face) { return patches.patches[patches.face_patch[face]].view; };
  for (const SeamEdge& s : seams) {
    const Eigen::Vector3d mid = 0.5 * (mesh.vertices[s.vertices[0]] + mesh.vertices[s.vertices[1]]);
    for (int side = 0; side < 2; ++side) samples.push_back({view_of(s.faces[side]), s.faces[side], mid});
  }
  out.midpoints = samples.size();
  for (const std::vector<int>& list : at_vertex) {
    for (int i : list) {
      samples.push_back({view_of(face_of[i]), face_of[i], mesh.vertices[patches.vertices[i].vertex]});
      owner.push_back(i);
    }
  }
  for (const SeamEdge& s : seams) {
    for (int side = 0; side < 2; ++side) {
      for (int end = 0; end < 2; ++end) {
        const Eigen::Vector3d& from = mesh.vertices[s.vertices[end]];
        const Eigen::Vector3d& to = mesh.vertices[s.vertices[1 - end]];
        samples.push_back({view_of(s.faces[side]), s.faces[side], from + kAlongEdge * (to - from)});
        owner.push_back(s.ends[side][end]);
      }
    }
  }
  return out;
}

// Pass 2's residuals: at each seam vertex, the mean of its patches' levelled colours less each's.
std::map<int, Eigen::Vector3f> SeamResiduals(const std::vector<std::vector<int>>& at_vertex,
                                             const std::vector<Eigen::Vector3f>& f,
                                             const std::vector<Eigen::Vector3f>& g) {
  std::map<int, Eigen::Vector3f> residual;
  for (const std::vector<int>& list : at_vertex) {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (int i : list) mean += f[i] + g[i];
    mean /= static_cast<float>(list.size());
    for (int i : list) residual[i] = mean - f[i] - g[i];
  }
  return residual;
}

}  // namespace

Levelling LevelPatches(const TriangleMesh& mesh, const FaceGeometry& geometry,
                       const FaceGraph& graph, const std::vector<DenseView>& views,
                       const Patches& patches, const ViewImageLoader& load,
                       const TexelColouring& colouring, const LevellingOptions& options,
                       ProgressSink& progress) {
  const std::size_t unknowns = patches.vertices.size();
  Levelling out;
  out.offsets.assign(unknowns, Eigen::Vector3f::Zero());
  const std::vector<SeamEdge> seams = SeamEdgesBetweenPatches(mesh, graph, patches);
  out.seam_edges = seams.size();
  // The patch vertices of each mesh vertex that two or more patches share.
  std::vector<std::vector<int>> at_vertex(mesh.vertices.size());
  for (std::size_t i = 0; i < unknowns; ++i) at_vertex[patches.vertices[i].vertex].push_back(static_cast<int>(i));
  std::vector<int> face_of(unknowns, -1);  // a face of each patch vertex's patch around it
  for (std::size_t f = 0; f < patches.face_patch.size(); ++f) {
    for (int k = 0; k < 3 && patches.face_patch[f] >= 0; ++k) face_of[patches.corners[3 * f + k]] = static_cast<int>(f);
  }
  std::erase_if(at_vertex, [](const std::vector<int>& list) { return list.size() < 2; });
  out.seam_vertices = at_vertex.size();
  const SeamSamples seam_samples = SamplesOf(mesh, patches, seams, at_vertex, face_of);
  const std::vector<Sample>& samples = seam_samples.samples;
  const std::vector<int>& owner = seam_samples.owner;
  const std::size_t midpoint_samples = seam_samples.midpoints;
  const std::vector<Eigen::Vector3f> colours =
      SampleColours(samples, geometry, views, load, colouring, progress);
  const std::vector<Eigen::Vector3f> midpoints(colours.begin(), colours.begin() + midpoint_samples);
  std::vector<Eigen::Vector3f> f(unknowns, Eigen::Vector3f::Zero());
  std::vector<int> count(unknowns, 0);
  for (std::size_t k = 0; k < owner.size(); ++k) {
    f[owner[k]] += colours[midpoint_samples + k];
    ++count[owner[k]];
  }
  for (std::size_t i = 0; i < unknowns; ++i) {
    if (count[i]) f[i] /= static_cast<float>(count[i]);
  }
  out.step_before = SeamStep(seams, midpoints, nullptr);
  const std::vector<std::pair<int, int>> edges = PatchEdges(patches);
  if (options.global && !at_vertex.empty()) {
    out.offsets = GlobalCorrections(patches, at_vertex, f, edges);
  }
  if (options.blend_width > 0 && !at_vertex.empty()) {
    const std::vector<Eigen::Vector3f> h =
        LocalBlend(unknowns, edges, ProjectPatchVertices(mesh, views, patches),
                   SeamResiduals(at_vertex, f, out.offsets), options.blend_width);
    for (std::size_t i = 0; i < unknowns; ++i) out.offsets[i] += h[i];
  }
  out.step_after = SeamStep(seams, midpoints, &out.offsets);
  return out;
}

}  // namespace benthic
