// Steps 3 and 4 of benthic-match: matching across frames (see matching/matching.h).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <memory>
#include <set>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/matching/pair_selection.h"
#include "match_steps.h"

namespace benthic {
namespace {

constexpr std::size_t kBlock = 64;  // image pairs per transaction

using ImagePair = std::pair<ImageId, ImageId>;

FramePairs SelectFramePairs(const MatchContext& c, const std::vector<std::vector<ImageId>>& units) {
  const MatchOptions& o = c.options;
  const int n = static_cast<int>(units.size());
  if (o.pairs == "exhaustive") return ExhaustivePairs(n);
  if (o.pairs == "sequential") return SequentialPairs(n, o.overlap);
  // Retrieval: the words of every image of a unit vote for the unit.
  std::vector<Descriptors> descriptors;
  for (const auto& unit : units) {
    for (ImageId id : unit) descriptors.push_back(c.db.ReadDescriptors(id).value_or(Descriptors{}));
  }
  std::vector<const Descriptors*> pointers;
  for (const auto& d : descriptors) pointers.push_back(&d);
  VocabularyOptions vo = o.vocabulary;
  vo.seed = static_cast<unsigned>(o.seed);
  const Vocabulary vocabulary = Vocabulary::Learn(pointers, vo);
  std::vector<std::vector<int>> words(n);
  std::size_t k = 0;
  for (int u = 0; u < n; ++u) {
    for (std::size_t i = 0; i < units[u].size(); ++i, ++k) {
      const auto w = vocabulary.Words(descriptors[k], vo.features_per_image);
      words[u].insert(words[u].end(), w.begin(), w.end());
    }
  }
  spdlog::info("match: retrieval with {} visual words", vocabulary.Size());
  return PairsFromRanking(RankBySimilarity(words, vocabulary.Size(), o.retrieval_k), o.retrieval_k);
}

std::vector<ImagePair> ImagePairs(const FramePairs& frame_pairs,
                                  const std::vector<std::vector<ImageId>>& units, bool within) {
  std::vector<ImagePair> pairs;
  if (within) {
    for (const auto& unit : units) {
      for (std::size_t a = 0; a < unit.size(); ++a) {
        for (std::size_t b = a + 1; b < unit.size(); ++b) pairs.emplace_back(unit[a], unit[b]);
      }
    }
  }
  for (const auto& [i, j] : frame_pairs) {
    for (ImageId a : units[i]) {
      for (ImageId b : units[j]) pairs.emplace_back(a, b);
    }
  }
  return pairs;
}

// One image's features as matching needs them.
struct ImageFeatures {
  const Camera* camera = nullptr;
  std::vector<Eigen::Vector2d> rays;
  std::unique_ptr<DescriptorIndex> index;
};

std::map<ImageId, ImageFeatures> LoadFeatures(const MatchContext& c, const std::vector<ImagePair>& pairs) {
  std::set<ImageId> ids;
  for (const auto& [a, b] : pairs) ids.insert({a, b});
  std::map<ImageId, ImageFeatures> out;
  Progress progress(c.progress, "match", "index features", ids.size());
  for (ImageId id : ids) {
    const Keypoints k = c.db.ReadKeypoints(id).value_or(Keypoints{});
    Descriptors d = c.db.ReadDescriptors(id).value_or(Descriptors{});
    if (k.rows != d.rows || (d.rows > 0 && d.cols != 128)) {
      throw BadInput(c.db.Path() + ": image " + std::to_string(id.value) +
                     " has mismatched or non-SIFT features (rerun benthic-features --force)");
    }
    ImageFeatures& f = out[id];
    f.camera = &c.cameras.at(c.camera_of.at(id));
    f.rays = KeypointRays(*f.camera, k);
    f.index = std::make_unique<DescriptorIndex>(std::move(d), c.options.trees,
                                                static_cast<unsigned>(c.options.seed) + id.value);
    progress.Advance();
  }
  return out;
}

struct PairResult {
  FeatureMatches matches;
  TwoViewGeometryRow geometry;
};

}  // namespace

AcrossStepResult MatchAcrossFrames(MatchContext& c, const std::vector<std::vector<ImageId>>& units,
                                   bool within_units) {
  AcrossStepResult result;
  const std::vector<ImagePair> all = ImagePairs(SelectFramePairs(c, units), units, within_units);
  const std::vector<std::int64_t> done_ids = c.db.ReadTwoViewGeometryPairIds();
  const std::set<std::int64_t> done(done_ids.begin(), done_ids.end());
  std::vector<ImagePair> todo;
  for (const auto& [a, b] : all) {
    if (!c.force && done.count(PairIdFromImageIds(a, b))) {
      ++result.skipped;
    } else {
      todo.emplace_back(a, b);
    }
  }
  spdlog::info("match: {} image pairs across frames ({} already done)", all.size(), result.skipped);
  if (todo.empty()) return result;
  const std::map<ImageId, ImageFeatures> features = LoadFeatures(c, todo);
  const MatchOptions& o = c.options;
  Progress progress(c.progress, "match", "pairs", todo.size());
  for (std::size_t begin = 0; begin < todo.size(); begin += kBlock) {
    const std::size_t end = std::min(todo.size(), begin + kBlock);
    std::vector<PairResult> block(end - begin);
    tbb::parallel_for(begin, end, std::size_t{1}, [&](std::size_t i) {
      const ImageFeatures& a = features.at(todo[i].first);
      const ImageFeatures& b = features.at(todo[i].second);
      PairResult& r = block[i - begin];
      r.matches = MatchDescriptors(*a.index, *b.index, o.descriptors);
      r.geometry = VerifyCalibrated(*a.camera, a.rays, *b.camera, b.rays, r.matches, o.verify);
      progress.Advance();
    });
    Database::Transaction transaction(c.db);
    for (std::size_t i = begin; i < end; ++i) {
      const PairResult& r = block[i - begin];
      c.db.WriteMatches(todo[i].first, todo[i].second, r.matches);
      c.db.WriteTwoViewGeometry(todo[i].first, todo[i].second, r.geometry);
      if (r.geometry.config == TwoViewConfig::kCalibrated) {
        ++result.verified;
        result.inliers += static_cast<long long>(r.geometry.inliers.size());
      }
    }
    transaction.Commit();
    result.pairs += static_cast<int>(end - begin);
  }
  progress.Finish();
  return result;
}

}  // namespace benthic
