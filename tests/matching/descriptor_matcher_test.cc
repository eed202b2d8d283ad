#include "benthic/matching/descriptor_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "testing/synthetic_rig.h"

namespace benthic {
namespace {

using namespace testing;

TEST(DescriptorMatcher, RecoversAPermutation) {
  std::mt19937 rng(11);
  Descriptors a, b;
  std::vector<std::vector<std::uint8_t>> originals;
  for (int i = 0; i < 800; ++i) originals.push_back(RandomDescriptor(rng));
  std::vector<int> permutation(800);
  std::iota(permutation.begin(), permutation.end(), 0);
  std::shuffle(permutation.begin(), permutation.end(), rng);
  for (const auto& d : originals) AppendDescriptor(a, d);
  for (int j = 0; j < 800; ++j) AppendDescriptor(b, Perturbed(originals[permutation[j]], rng, 4));
  const DescriptorIndex ia(a, 4, 1), ib(b, 4, 2);
  const FeatureMatches matches = MatchDescriptors(ia, ib, DescriptorMatchOptions{});
  EXPECT_GT(matches.size(), 790u);  // FLANN's search is approximate
  for (const auto& [i, j] : matches) EXPECT_EQ(permutation[j], static_cast<int>(i));
}

TEST(DescriptorMatcher, RatioTestRejectsTwins) {
  std::mt19937 rng(12);
  Descriptors a, b;
  for (int i = 0; i < 50; ++i) AppendDescriptor(a, RandomDescriptor(rng));
  // b holds two near-copies of a[0]; its other descriptors are unrelated.
  AppendDescriptor(b, Perturbed({a.data.begin(), a.data.begin() + 128}, rng, 2));
  AppendDescriptor(b, Perturbed({a.data.begin(), a.data.begin() + 128}, rng, 2));
  for (int i = 0; i < 50; ++i) AppendDescriptor(b, RandomDescriptor(rng));
  const DescriptorIndex ia(a, 4, 1), ib(b, 4, 2);
  for (const auto& [i, j] : MatchDescriptors(ia, ib, DescriptorMatchOptions{})) {
    EXPECT_NE(i, 0u);
  }
  // The control: with one of the two copies gone, a[0] matches it.
  Descriptors single;
  single.cols = 128;
  single.rows = b.rows - 1;
  single.data.assign(b.data.begin() + 128, b.data.end());
  const DescriptorIndex is(single, 4, 3);
  const FeatureMatches control = MatchDescriptors(ia, is, DescriptorMatchOptions{});
  EXPECT_NE(std::find(control.begin(), control.end(), std::make_pair(0u, 0u)), control.end());
}

TEST(DescriptorMatcher, TooFewDescriptorsMatchNothing) {
  std::mt19937 rng(14);
  Descriptors one, many;
  AppendDescriptor(one, RandomDescriptor(rng));
  for (int i = 0; i < 10; ++i) AppendDescriptor(many, RandomDescriptor(rng));
  const DescriptorIndex a(one, 4, 1), b(many, 4, 1);
  EXPECT_TRUE(MatchDescriptors(a, b, DescriptorMatchOptions{}).empty());
}

}  // namespace
}  // namespace benthic
