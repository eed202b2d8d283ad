#include "benthic/texture/alpha_expansion.h"

#include <maxflow.h>

#include <algorithm>
#include <limits>

#include "benthic/core/error.h"

namespace benthic {
namespace {

using Graph = maxflow::Graph_DDD;

[[noreturn]] void GraphError(const char* what) {
  throw InternalError(std::string("alpha-expansion: max-flow: ") + what);
}

double CostOf(const std::vector<LabelCost>& candidates, int label) {
  for (const LabelCost& c : candidates) {
    if (c.label == label) return c.cost;
  }
  return std::numeric_limits<double>::infinity();
}

struct Expansion {
  const MrfProblem& problem;
  const std::vector<std::vector<int>>& node_edges;  // per node: indices into problem.edges
  std::vector<int>& labels;
  std::vector<int> graph_index;                     // per node: its graph node, -1 outside

  // One expansion move on `alpha` over `nodes` (those that list alpha); true when a label changed.
  bool Expand(int alpha, const std::vector<int>& nodes) {
    std::vector<int> members;
    for (int p : nodes) {
      if (labels[p] != alpha) members.push_back(p);
    }
    if (members.empty()) return false;
    std::size_t degree = 0;
    for (int p : members) degree += node_edges[p].size();
    Graph graph(static_cast<int>(members.size()), static_cast<int>(degree) + 1, GraphError);
    graph.add_node(static_cast<int>(members.size()));
    for (std::size_t i = 0; i < members.size(); ++i) graph_index[members[i]] = static_cast<int>(i);
    // Energy of x_i (0: keep the label, 1: take alpha), gathered per node before it is added.
    std::vector<double> e0(members.size()), e1(members.size());
    for (std::size_t i = 0; i < members.size(); ++i) {
      e0[i] = CostOf(problem.candidates[members[i]], labels[members[i]]);
      e1[i] = CostOf(problem.candidates[members[i]], alpha);
    }
    for (std::size_t i = 0; i < members.size(); ++i) {
      const int p = members[i];
      for (int e : node_edges[p]) {
        const MrfProblem::Edge& edge = problem.edges[e];
        const int q = edge.p == p ? edge.q : edge.p;
        const double w = edge.weight;
        const int j = graph_index[q];
        if (j < 0) {  // q keeps its label
          e0[i] += labels[p] != labels[q] ? w : 0;
          e1[i] += alpha != labels[q] ? w : 0;
        } else if (static_cast<std::size_t>(j) > i) {
          // A = V(l_p, l_q), B = V(l_p, alpha) = w, C = V(alpha, l_q) = w, D = 0:
          // E = A + (C - A) x_p + (D - C) x_q + (B + C - A - D) (1 - x_p) x_q
          const double a = labels[p] != labels[q] ? w : 0;
          e1[i] += w - a;
          e1[j] -= w;
          graph.add_edge(static_cast<int>(i), j, 2 * w - a, 0);
        }
      }
    }
    for (std::size_t i = 0; i < members.size(); ++i) {
      const double low = std::min(e0[i], e1[i]);
      // Paid on the source side when the node ends in the sink (x = 1), and the other way.
      graph.add_tweights(static_cast<int>(i), e1[i] - low, e0[i] - low);
    }
    graph.maxflow();
    bool changed = false;
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (graph.what_segment(static_cast<int>(i)) == Graph::SINK) {
        labels[members[i]] = alpha;
        changed = true;
      }
      graph_index[members[i]] = -1;
    }
    return changed;
  }
};

}  // namespace

double MrfEnergy(const MrfProblem& problem, const std::vector<int>& labels) {
  double energy = 0;
  for (std::size_t p = 0; p < problem.candidates.size(); ++p) {
    energy += CostOf(problem.candidates[p], labels[p]);
  }
  for (const MrfProblem::Edge& e : problem.edges) energy += labels[e.p] != labels[e.q] ? e.weight : 0;
  return energy;
}

MrfSolution SolveAlphaExpansion(const MrfProblem& problem, int max_sweeps) {
  const std::size_t n = problem.candidates.size();
  MrfSolution solution;
  solution.labels.resize(n);
  std::vector<std::vector<int>> nodes_with(problem.labels);
  for (std::size_t p = 0; p < n; ++p) {
    const auto& list = problem.candidates[p];
    Ensure(!list.empty(), "alpha-expansion: node " + std::to_string(p) + " has no candidate label");
    const LabelCost* best = &list.front();
    for (const LabelCost& c : list) {
      Ensure(c.label >= 0 && c.label < problem.labels, "alpha-expansion: label out of range");
      if (c.cost < best->cost || (c.cost == best->cost && c.label < best->label)) best = &c;
      nodes_with[c.label].push_back(static_cast<int>(p));
    }
    solution.labels[p] = best->label;
  }
  std::vector<std::vector<int>> node_edges(n);
  for (std::size_t e = 0; e < problem.edges.size(); ++e) {
    node_edges[problem.edges[e].p].push_back(static_cast<int>(e));
    node_edges[problem.edges[e].q].push_back(static_cast<int>(e));
  }
  Expansion expansion{problem, node_edges, solution.labels, std::vector<int>(n, -1)};
  for (solution.sweeps = 1; solution.sweeps <= max_sweeps; ++solution.sweeps) {
    bool changed = false;
    for (int alpha = 0; alpha < problem.labels; ++alpha) {
      if (nodes_with[alpha].size() > 0) changed |= expansion.Expand(alpha, nodes_with[alpha]);
    }
    if (!changed) break;
  }
  solution.sweeps = std::min(solution.sweeps, max_sweeps);
  solution.energy = MrfEnergy(problem, solution.labels);
  return solution;
}

}  // namespace benthic
