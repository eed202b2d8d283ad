#pragma once
// A Markov random field with a Potts smoothness term, solved by alpha-expansion (Boykov,
// Veksler and Zabih 2001), each expansion a minimum cut computed by Boykov and Kolmogorov's
// max-flow (Debian's libmaxflow-dev):
//
//   E(l) = sum over nodes p of D_p(l_p) + sum over edges (p, q) of w_pq [l_p != l_q]
//
// Each node has its own candidate labels with their data costs; a label a node does not list is
// not allowed for it. An expansion on label a lets every node that lists a keep its label or
// take a; the best such move is one minimum cut (the Potts term is a metric, so the move's
// binary energy is submodular). Only nodes that list a enter the expansion's graph; their edges
// to the others become unary terms. Sweeps over every label are repeated until one changes
// nothing (or `max_sweeps`). The result is a local minimum within twice the optimum for Potts.
#include <vector>

namespace benthic {

struct LabelCost {
  int label = 0;
  double cost = 0;  // D_p(label), not negative
};

struct MrfProblem {
  int labels = 0;                                   // labels are 0 .. labels - 1
  std::vector<std::vector<LabelCost>> candidates;   // per node, at least one
  struct Edge {
    int p = 0, q = 0;
    double weight = 0;  // w_pq, not negative
  };
  std::vector<Edge> edges;
};

struct MrfSolution {
  std::vector<int> labels;  // per node
  double energy = 0;
  int sweeps = 0;           // sweeps run (the last changed nothing, unless max_sweeps stopped it)
};

// Starts from each node's cheapest candidate. InternalError for a node without candidates or a
// label out of range.
MrfSolution SolveAlphaExpansion(const MrfProblem& problem, int max_sweeps = 10);

// E(labels); +infinity when a node has a label it does not list.
double MrfEnergy(const MrfProblem& problem, const std::vector<int>& labels);

}  // namespace benthic
