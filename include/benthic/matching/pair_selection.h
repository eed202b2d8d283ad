#pragma once
// Which frames are matched with which, by position in the survey order (0 .. n-1); every pair
// (i, j) has i < j and appears once.
//   exhaustive   all n (n - 1) / 2 pairs
//   sequential   each frame with the next `overlap` frames: linear in n
//   retrieval    each frame with its `top_k` most similar frames by bag of visual words
//                (matching/vocabulary.h): linear in n, and it finds the loop closures of a
//                lawnmower survey, where the second leg passes over the first
#include <utility>
#include <vector>

namespace benthic {

using FramePairs = std::vector<std::pair<int, int>>;

FramePairs ExhaustivePairs(int n);
FramePairs SequentialPairs(int n, int overlap);
// The union of each frame's `top_k` most similar others; `similar[i]` lists frame i's best
// matches, most similar first.
FramePairs PairsFromRanking(const std::vector<std::vector<int>>& similar, int top_k);

}  // namespace benthic
