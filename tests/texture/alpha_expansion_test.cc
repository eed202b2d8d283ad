// Alpha-expansion against the exact optimum found by trying every labelling of small graphs.
#include "benthic/texture/alpha_expansion.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace benthic {
namespace {

// The least energy over every labelling (each node's candidates).
double BruteForce(const MrfProblem& problem, std::vector<int>* best_labels) {
  const std::size_t n = problem.candidates.size();
  std::vector<std::size_t> pick(n, 0);
  std::vector<int> labels(n);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    for (std::size_t p = 0; p < n; ++p) labels[p] = problem.candidates[p][pick[p]].label;
    const double e = MrfEnergy(problem, labels);
    if (e < best) {
      best = e;
      *best_labels = labels;
    }
    std::size_t p = 0;
    while (p < n && ++pick[p] == problem.candidates[p].size()) pick[p++] = 0;
    if (p == n) break;
  }
  return best;
}

// A 3 x 3 grid, 3 labels, every node lists every label.
MrfProblem Grid(const std::vector<std::array<double, 3>>& costs, double weight) {
  MrfProblem problem;
  problem.labels = 3;
  for (const auto& c : costs) problem.candidates.push_back({{0, c[0]}, {1, c[1]}, {2, c[2]}});
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) {
      if (x + 1 < 3) problem.edges.push_back({3 * y + x, 3 * y + x + 1, weight});
      if (y + 1 < 3) problem.edges.push_back({3 * y + x, 3 * (y + 1) + x, weight});
    }
  }
  return problem;
}

TEST(AlphaExpansion, WithoutSmoothnessEachNodeTakesItsCheapestLabel) {
  const MrfProblem problem = Grid({{0.1, 0.5, 0.9}, {0.9, 0.1, 0.5}, {0.5, 0.9, 0.1},
                                   {0.2, 0.3, 0.4}, {0.4, 0.2, 0.3}, {0.3, 0.4, 0.2},
                                   {0.0, 1.0, 1.0}, {1.0, 0.0, 1.0}, {1.0, 1.0, 0.0}},
                                  0.0);
  const MrfSolution s = SolveAlphaExpansion(problem);
  EXPECT_EQ(s.labels, (std::vector<int>{0, 1, 2, 0, 1, 2, 0, 1, 2}));
  EXPECT_NEAR(s.energy, 0.1 * 3 + 0.2 * 3, 1e-12);
}

TEST(AlphaExpansion, StrongSmoothnessGivesOneLabel) {
  // Label 1 costs least in total (2.1 against 2.9 and 4.0) though only 4 nodes prefer it.
  const MrfProblem problem = Grid({{0.1, 0.3, 0.5}, {0.2, 0.1, 0.5}, {0.5, 0.1, 0.4},
                                   {0.3, 0.2, 0.4}, {0.4, 0.2, 0.5}, {0.2, 0.3, 0.4},
                                   {0.4, 0.3, 0.4}, {0.5, 0.3, 0.5}, {0.3, 0.3, 0.4}},
                                  10.0);
  const MrfSolution s = SolveAlphaExpansion(problem);
  EXPECT_EQ(s.labels, std::vector<int>(9, 1));
  EXPECT_NEAR(s.energy, 2.1, 1e-12);
}

TEST(AlphaExpansion, FindsTheExactOptimumOfRandomSmallProblems) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> cost(0, 1);
  int exact = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<std::array<double, 3>> costs(9);
    for (auto& c : costs) c = {cost(random), cost(random), cost(random)};
    const MrfProblem problem = Grid(costs, 0.05 + 0.4 * cost(random));
    std::vector<int> optimum;
    const double best = BruteForce(problem, &optimum);
    const MrfSolution s = SolveAlphaExpansion(problem);
    EXPECT_NEAR(s.energy, MrfEnergy(problem, s.labels), 1e-12);
    EXPECT_LE(s.energy, 2 * best + 1e-12);  // the Potts guarantee
    exact += std::abs(s.energy - best) < 1e-9;
  }
  std::printf("alpha-expansion found the exact optimum of %d of 40 problems\n", exact);
  // Alpha-expansion is not exact in general, but on these grids it finds the optimum nearly
  // always (measured: 39 of 40).
  EXPECT_GE(exact, 38);
}

TEST(AlphaExpansion, KeepsEachNodeToItsCandidates) {
  // A chain 0 - 1 - 2: node 1 cannot take label 0, whatever its neighbours pull.
  MrfProblem problem;
  problem.labels = 2;
  problem.candidates = {{{0, 0.0}, {1, 1.0}}, {{1, 0.5}}, {{0, 0.0}, {1, 1.0}}};
  problem.edges = {{0, 1, 2.0}, {1, 2, 2.0}};
  const MrfSolution s = SolveAlphaExpansion(problem);
  EXPECT_EQ(s.labels, (std::vector<int>{1, 1, 1}));  // 1 + 0.5 + 1 beats 0.5 + 4
  EXPECT_NEAR(s.energy, 2.5, 1e-12);
}

}  // namespace
}  // namespace benthic
