#include "benthic/matching/pair_selection.h"

#include <algorithm>
#include <set>

namespace benthic {

FramePairs ExhaustivePairs(int n) {
  FramePairs pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
  }
  return pairs;
}

FramePairs SequentialPairs(int n, int overlap) {
  FramePairs pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n && j <= i + overlap; ++j) pairs.emplace_back(i, j);
  }
  return pairs;
}

FramePairs PairsFromRanking(const std::vector<std::vector<int>>& similar, int top_k) {
  std::set<std::pair<int, int>> unique;
  for (std::size_t i = 0; i < similar.size(); ++i) {
    const std::size_t k = std::min<std::size_t>(similar[i].size(), top_k);
    for (std::size_t r = 0; r < k; ++r) {
      const int a = static_cast<int>(i), b = similar[i][r];
      if (a != b) unique.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return FramePairs(unique.begin(), unique.end());
}

}  // namespace benthic
