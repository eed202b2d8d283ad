#include "benthic/texture/view_selection.h"

#include <algorithm>

#include "benthic/texture/alpha_expansion.h"

namespace benthic {

ViewSelection SelectViews(const FaceObservations& observations, const FaceGraph& graph,
                          int views, const ViewSelectionOptions& options) {
  const std::size_t faces = observations.faces.size();
  MrfProblem problem;
  problem.labels = views + 1;  // the last one: no view
  const int none = views;
  problem.candidates.resize(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    const std::vector<FaceObservation>& list = observations.faces[f];
    auto& candidates = problem.candidates[f];
    const std::size_t count = std::min(list.size(), static_cast<std::size_t>(options.max_views));
    if (count == 0) {
      candidates.push_back({none, 0});
      continue;
    }
    double best = 0;
    for (std::size_t k = 0; k < count; ++k) best = std::max(best, static_cast<double>(list[k].quality));
    for (std::size_t k = 0; k < count; ++k) {
      const double cost = best > 0 ? 1 - list[k].quality / best : 0;
      candidates.push_back({list[k].view, std::clamp(cost, 0.0, 1.0)});
    }
  }
  for (const FaceGraph::Edge& e : graph.edges) {
    problem.edges.push_back({e.a, e.b, options.smoothness});
  }
  const MrfSolution solution = SolveAlphaExpansion(problem, options.max_sweeps);
  ViewSelection selection;
  selection.labels = solution.labels;
  for (int& label : selection.labels) {
    if (label == none) {
      label = -1;
      ++selection.untextured;
    }
  }
  selection.energy = solution.energy;
  selection.sweeps = solution.sweeps;
  return selection;
}

}  // namespace benthic
