#include <gtest/gtest.h>

#include "benthic/matching/pair_selection.h"
#include "benthic/core/error.h"
#include "benthic/matching/vocabulary.h"
#include "testing/synthetic_rig.h"

namespace benthic {
namespace {

using namespace testing;

TEST(PairSelection, Counts) {
  EXPECT_EQ(ExhaustivePairs(10).size(), 45u);
  EXPECT_EQ(SequentialPairs(10, 3).size(), 9u + 8u + 7u);
  EXPECT_EQ(SequentialPairs(1, 3).size(), 0u);
  for (const auto& [i, j] : SequentialPairs(50, 4)) {
    EXPECT_LT(i, j);
    EXPECT_LE(j - i, 4);
  }
  EXPECT_EQ(PairsFromRanking({{1, 2}, {0}, {0}}, 5), (FramePairs{{0, 1}, {0, 2}}));
}

TEST(Retrieval, FramesOfOnePlaceRankFirst) {
  // Six places, each seen by frames p and p + 6 (a lawnmower's two legs): the partner must
  // be the most similar frame of each.
  std::mt19937 rng(21);
  std::vector<std::vector<std::vector<std::uint8_t>>> places(6);
  for (auto& place : places) {
    for (int i = 0; i < 300; ++i) place.push_back(RandomDescriptor(rng));
  }
  std::vector<Descriptors> frames(12);
  for (int f = 0; f < 12; ++f) {
    for (const auto& d : places[f % 6]) AppendDescriptor(frames[f], Perturbed(d, rng, 6));
  }
  std::vector<const Descriptors*> pointers;
  for (const auto& d : frames) pointers.push_back(&d);
  VocabularyOptions o;
  o.words = 256;
  const Vocabulary vocabulary = Vocabulary::Learn(pointers, o);
  EXPECT_GT(vocabulary.Size(), 100);
  std::vector<std::vector<int>> words;
  for (const auto& d : frames) words.push_back(vocabulary.Words(d, 1000));
  const auto ranking = RankBySimilarity(words, vocabulary.Size(), 3);
  for (int f = 0; f < 12; ++f) {
    ASSERT_FALSE(ranking[f].empty());
    EXPECT_EQ(ranking[f][0], (f + 6) % 12) << "frame " << f;
  }
}

TEST(Retrieval, TooFewFeaturesIsBadInput) {
  Descriptors few;
  std::mt19937 rng(1);
  for (int i = 0; i < 5; ++i) AppendDescriptor(few, RandomDescriptor(rng));
  EXPECT_THROW(Vocabulary::Learn({&few}, VocabularyOptions{}), BadInput);
}

}  // namespace
}  // namespace benthic
