// benthic-features and benthic-match on a small synthetic survey, as a user runs them, and the
// real colmap reading what they store.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "benthic/camera/rig.h"
#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "benthic/features/sift.h"
#include "benthic/image/depth_map.h"
#include "benthic/image/image.h"
#include "benthic/image/image_io.h"
#include "benthic/matching/stereo_check.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

// One survey for the whole suite: 12 frames of the tank at 340 x 256, colour-corrected.
class MatchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    base_ = *dir_ / "base";
    const auto run = [](const std::string& command) {
      const CommandResult r = RunCommand(command);
      ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
    };
    run(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig highend --scale 0.25 "
        "--frames 12 --out " + Quote(survey_));
    run(InitStereo(base_, survey_));
    run(Stage("benthic-colour", base_));
  }
  static void TearDownTestSuite() { delete dir_; }

  // A copy of the colour-corrected project for one test.
  std::string FreshProject(const std::string& name) {
    const std::string p = scratch_ / name;
    fs::copy(base_, p, fs::copy_options::recursive);
    return p;
  }

  static ScratchDir* dir_;
  static std::string survey_, base_;
  ScratchDir scratch_;
};
ScratchDir* MatchCli::dir_ = nullptr;
std::string MatchCli::survey_;
std::string MatchCli::base_;

TEST_F(MatchCli, FeaturesForEveryImageThenSkippedUnlessForced) {
  const std::string p = FreshProject("p");
  const CommandResult r = RunCommand(Stage("benthic-features", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Database db = Database::Open(DatabasePathOf(p));
  ASSERT_EQ(db.ReadKeypointImageIds().size(), 24u);
  for (const auto& image : db.ReadImages()) {
    const auto k = db.ReadKeypoints(image.image_id);
    const auto d = db.ReadDescriptors(image.image_id);
    ASSERT_TRUE(k && d);
    EXPECT_GT(k->rows, 50) << image.name;
    EXPECT_EQ(k->cols, 6);
    EXPECT_EQ(d->rows, k->rows);
    EXPECT_EQ(d->cols, 128);
  }
  const auto first = db.ReadKeypoints(ImageId(1))->data;
  db.Close();
  const CommandResult again = RunCommand(Stage("benthic-features", p));
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("0 image(s) done"), std::string::npos) << again.err;
  ASSERT_EQ(RunCommand(Stage("benthic-features", p, "--force")).exit_code, 0);
  Database after = Database::Open(DatabasePathOf(p));
  EXPECT_EQ(after.ReadKeypoints(ImageId(1))->data, first);  // deterministic
  EXPECT_EQ(after.ReadStageRuns().back().stage, "features");
  EXPECT_EQ(after.ReadStageRuns().back().outcome, "success");
}

TEST_F(MatchCli, StereoMatchesLieOnTheGroundTruthSurface) {
  const std::string p = FreshProject("p");
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  const CommandResult r = RunCommand(Stage("benthic-match", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Project project = Project::Open(p);
  const Database& db = project.Db();
  const StereoGeometry geometry(ReadStereoRigs(db).begin()->second);
  std::map<ImageId, std::string> names;
  for (const auto& image : db.ReadImages()) names[image.image_id] = image.name;
  StereoCheck total;
  for (const auto& frame : db.ReadFrames()) {
    const auto matches = db.ReadTwoViewGeometry(frame.left_image_id, frame.right_image_id);
    ASSERT_TRUE(matches.has_value());
    EXPECT_EQ(matches->config, TwoViewConfig::kCalibrated);
    const std::string stem = fs::path(names.at(frame.left_image_id)).stem().string();
    const DepthMap truth = ReadDepthImage(survey_ + "/gt/depth/" + stem + ".tif");
    const StereoCheck c = CheckStereoMatches(geometry, *db.ReadKeypoints(frame.left_image_id),
                                             *db.ReadKeypoints(frame.right_image_id),
                                             matches->inliers, truth);
    total.matches += c.matches;
    total.within += c.within;
    total.no_ground_truth += c.no_ground_truth;
  }
  EXPECT_GT(total.matches, 12 * 100);
  // 99.9 % on the full-size survey and on these 340 x 256 images (benchmarks/matching).
  EXPECT_GE(total.Fraction(), 0.99) << total.within << " of " << total.matches;
  // Across frames: consecutive left images overlap, so their pairs verify. Mid-survey frames:
  // the tank's end frames have about 100 features, and FLANN's random trees (matching/
  // descriptor_matcher.h) put their pair's inlier count either side of 50 from run to run.
  const auto frames = db.ReadFrames();
  const auto next = db.ReadTwoViewGeometry(frames[5].left_image_id, frames[6].left_image_id);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->config, TwoViewConfig::kCalibrated);
  EXPECT_GT(next->inliers.size(), 50u);
  // Left images only: no right-right pair across frames.
  EXPECT_FALSE(db.ReadTwoViewGeometry(frames[0].right_image_id, frames[1].right_image_id));
}

TEST_F(MatchCli, RerunSkipsWhatIsDoneAndModesAndPairsChange) {
  const std::string p = FreshProject("p");
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  ASSERT_EQ(RunCommand(Stage("benthic-match", p, "--pairs sequential --overlap 2")).exit_code, 0);
  // 12 stereo pairs + 11 + 10 sequential pairs.
  EXPECT_EQ(Database::Open(DatabasePathOf(p)).CountRows("two_view_geometries"), 12 + 21);
  const CommandResult again = RunCommand(Stage("benthic-match", p, "--pairs sequential --overlap 2"));
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("33 pairs already done"), std::string::npos) << again.err;
  // Mono: every image its own camera: all 24 * 23 / 2 pairs.
  ASSERT_EQ(RunCommand(Stage("benthic-match", p, "--mono")).exit_code, 0);
  EXPECT_EQ(Database::Open(DatabasePathOf(p)).CountRows("two_view_geometries"), 276);
}

// Every match's keypoint index is within its images' keypoints.
void ExpectMatchesFitTheFeatures(const Database& db) {
  for (const std::int64_t pair : db.ReadTwoViewGeometryPairIds()) {
    const auto [a, b] = ImageIdsFromPairId(pair);
    const int na = db.ReadKeypoints(a)->rows, nb = db.ReadKeypoints(b)->rows;
    const TwoViewGeometryRow geometry = *db.ReadTwoViewGeometry(a, b);
    for (const auto& [i, j] : geometry.inliers) {
      ASSERT_TRUE(static_cast<int>(i) < na && static_cast<int>(j) < nb)
          << a.value << " " << b.value << ": " << i << " of " << na << ", " << j << " of " << nb;
    }
  }
}

// The issue's reproduction: after benthic-features --force with other options, benthic-match
// said every pair was "already done" (matches of the old keypoints) and benthic-sfm could not
// start a model; after a stereo match, --mono reused the stereo-verified pairs.
TEST_F(MatchCli, MatchesOfOtherFeaturesOrAnotherModeAreNotDone) {
  const std::string p = FreshProject("p");
  const std::string sequential = "--pairs sequential --overlap 2";
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  ASSERT_EQ(RunCommand(Stage("benthic-match", p, sequential)).exit_code, 0);
  // Other features: the old matches go with the old keypoints.
  const CommandResult features = RunCommand(Stage("benthic-features", p, "--max-features 150"));
  ASSERT_EQ(features.exit_code, 0) << features.err;
  EXPECT_NE(features.err.find("extracting every image again"), std::string::npos) << features.err;
  EXPECT_EQ(Database::Open(DatabasePathOf(p)).CountRows("two_view_geometries"), 0);
  const CommandResult sfm = RunCommand(Stage("benthic-sfm", p));
  EXPECT_EQ(sfm.exit_code, 2);
  EXPECT_NE(sfm.err.find("run benthic-match"), std::string::npos) << sfm.err;
  const CommandResult match = RunCommand(Stage("benthic-match", p, sequential));
  ASSERT_EQ(match.exit_code, 0) << match.err;
  EXPECT_NE(match.err.find("(0 already done)"), std::string::npos) << match.err;
  ExpectMatchesFitTheFeatures(Database::Open(DatabasePathOf(p)));
  // Another selection of pairs keeps the pairs done; another mode does not.
  const CommandResult more = RunCommand(Stage("benthic-match", p, "--pairs sequential --overlap 3"));
  EXPECT_NE(more.err.find("21 already done"), std::string::npos) << more.err;
  const CommandResult mono = RunCommand(Stage("benthic-match", p, "--mono " + sequential));
  ASSERT_EQ(mono.exit_code, 0) << mono.err;
  EXPECT_NE(mono.err.find("matching every pair again"), std::string::npos) << mono.err;
  EXPECT_NE(mono.err.find("(0 already done)"), std::string::npos) << mono.err;
  // The same options again: every pair is done.
  const CommandResult again = RunCommand(Stage("benthic-match", p, "--mono " + sequential));
  EXPECT_EQ(again.err.find("matching every pair again"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("(0 already done)"), std::string::npos) << again.err;
}

TEST_F(MatchCli, RetrievalAndAllImages) {
  const std::string p = FreshProject("p");
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  const CommandResult r =
      RunCommand(Stage("benthic-match", p, "--pairs retrieval --retrieval-k 2 --all-images"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("visual words"), std::string::npos);
  Database db = Database::Open(DatabasePathOf(p));
  const auto frames = db.ReadFrames();
  // Each frame's two most similar frames, 4 image pairs per frame pair: at most 12 * 2 * 4.
  const std::int64_t rows = db.CountRows("two_view_geometries") - 12;
  EXPECT_GE(rows, 11 * 4);  // at least a chain through all frames
  EXPECT_LE(rows, 12 * 2 * 4);
  EXPECT_EQ(rows % 4, 0);
}

TEST_F(MatchCli, ColmapMatchesOurFeaturesAndMapsOurMatches) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  const std::string p = FreshProject("p");
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  // colmap's own matcher on benthic's features (a copy of the database).
  const std::string copy = scratch_ / "colmap.db";
  fs::copy_file(DatabasePathOf(p), copy);
  const CommandResult m = RunCommand(Quote(Colmap()) + " exhaustive_matcher --database_path " +
                                     Quote(copy) + " --SiftMatching.use_gpu 0 --SiftMatching.num_threads 2");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_GT(Database::Open(copy).CountRows("two_view_geometries"), 20);
  // colmap's mapper on benthic's matches.
  ASSERT_EQ(RunCommand(Stage("benthic-match", p)).exit_code, 0);
  fs::create_directories(scratch_ / "sparse");
  const std::string root = *Database::Open(DatabasePathOf(p)).Meta("image_root");
  const CommandResult map = RunCommand(
      Quote(Colmap()) + " mapper --database_path " + Quote(DatabasePathOf(p)) + " --image_path " +
      Quote(root) + " --output_path " + Quote(scratch_ / "sparse") +
      " --Mapper.num_threads 2 --Mapper.extract_colors 0 "
      "--Mapper.ba_global_max_num_iterations 10 --Mapper.ba_local_max_num_iterations 10");
  ASSERT_EQ(map.exit_code, 0) << map.err;
  // colmap's start can be poor (once, in CI, a first model of 2 images); it then starts
  // another model from the images left, so the largest model is what tells.
  int largest = 0;
  for (const auto& model : fs::directory_iterator(scratch_ / "sparse")) {
    const CommandResult analysed =
        RunCommand(Quote(Colmap()) + " model_analyzer --path " + Quote(model.path().string()));
    ASSERT_EQ(analysed.exit_code, 0) << analysed.err;
    const std::string text = analysed.out + analysed.err;
    const auto at = text.find("Registered images: ");
    ASSERT_NE(at, std::string::npos) << text;
    largest = std::max(largest, std::stoi(text.substr(at + 19)));
  }
  EXPECT_GE(largest, 12);  // of 24 (all 24 in the runs here)
}

TEST_F(MatchCli, ImageWithoutTextureHasNoFeaturesAndAWarning) {
  // A survey of one textured frame and one uniform grey frame.
  const std::string survey = scratch_ / "blank";
  const Image source = ReadImage(survey_ + "/left/0001.png");
  const std::vector<std::uint8_t> grey(std::size_t(source.Width()) * source.Height() * 3, 100);
  for (const std::string side : {"left", "right"}) {
    fs::create_directories(survey + "/" + side);
    fs::copy_file(survey_ + "/" + side + "/0005.png", survey + "/" + side + "/0000.png");
    WriteImage8(survey + "/" + side + "/0001.png", grey.data(), source.Width(), source.Height(), 3);
  }
  fs::copy_file(survey_ + "/calibration.yaml", survey + "/calibration.yaml");
  const std::string p = scratch_ / "p";
  ASSERT_EQ(RunCommand(InitStereo(p, survey)).exit_code, 0);
  const CommandResult r = RunCommand(Stage("benthic-features", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("left/0001.png: no features found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 without any"), std::string::npos) << r.err;
  Database db = Database::Open(DatabasePathOf(p));
  for (const auto& image : db.ReadImages()) {
    const auto k = db.ReadKeypoints(image.image_id);
    ASSERT_TRUE(k.has_value()) << image.name;  // recorded as done, with no rows
    EXPECT_EQ(k->rows == 0, image.name.find("0001") != std::string::npos) << image.name;
  }
  db.Close();
  const CommandResult m = RunCommand(Stage("benthic-match", p, "--min-depth 0.5 --max-depth 3"));
  EXPECT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find("no stereo matches"), std::string::npos) << m.err;
}

// Killed with SIGKILL part-way, each stage leaves a sound database whose finished images and
// pairs are complete, and a rerun finishes the job.
TEST_F(MatchCli, KilledRunsResume) {
  const std::string clean = FreshProject("clean");
  ASSERT_EQ(RunCommand(Stage("benthic-features", clean, "--threads 1")).exit_code, 0);
  std::map<ImageId, int> expected;
  {
    Database db = Database::Open(DatabasePathOf(clean));
    for (const auto& image : db.ReadImages()) expected[image.image_id] = db.ReadKeypoints(image.image_id)->rows;
  }
  const auto timed = [](const std::string& command) {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(RunCommand(command).exit_code, 0) << command;
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
  };
  const auto match_time = timed(Stage("benthic-match", clean, "--threads 1"));
  const std::int64_t pairs = Database::Open(DatabasePathOf(clean)).CountRows("two_view_geometries");
  int killed = 0;  // runs that were still going when killed
  for (const double at : {0.3, 0.7}) {
    // Features: kill, check, resume.
    const std::string q = FreshProject("features-" + std::to_string(at));
    const std::vector<std::string> features = {Tool("benthic-features"), "--project", q,
                                               "--progress", "none", "--threads", "1"};
    const auto full = timed(Stage("benthic-features", FreshProject("timing-" + std::to_string(at)), "--threads 1"));
    killed += RunAndKill(features, std::chrono::microseconds(static_cast<long>(at * full.count())));
    {
      Database db = Database::Open(DatabasePathOf(q));
      EXPECT_EQ(db.IntegrityCheck(), "ok");
      for (ImageId id : db.ReadKeypointImageIds()) {
        EXPECT_EQ(db.ReadKeypoints(id)->rows, expected.at(id));
        EXPECT_EQ(db.ReadDescriptors(id)->rows, expected.at(id));
      }
    }
    ASSERT_EQ(RunCommand(Stage("benthic-features", q)).exit_code, 0);
    EXPECT_EQ(Database::Open(DatabasePathOf(q)).ReadKeypointImageIds().size(), expected.size());
    // Match: kill, check, resume.
    const std::vector<std::string> match = {Tool("benthic-match"), "--project", q,
                                            "--progress", "none", "--threads", "1"};
    killed += RunAndKill(match, std::chrono::microseconds(static_cast<long>(at * match_time.count())));
    EXPECT_EQ(Database::Open(DatabasePathOf(q)).IntegrityCheck(), "ok");
    ASSERT_EQ(RunCommand(Stage("benthic-match", q)).exit_code, 0);
    Database db = Database::Open(DatabasePathOf(q));
    EXPECT_EQ(db.CountRows("two_view_geometries"), pairs);
    EXPECT_EQ(db.CountRows("matches"), pairs);
  }
  EXPECT_GE(killed, 2) << "the kills came too late to test anything";
}

TEST_F(MatchCli, BadInput) {
  const std::string p = FreshProject("p");
  // Matching before features: exit 2, naming what to run.
  CommandResult r = RunCommand(Stage("benthic-match", p));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no features"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("benthic-features"), std::string::npos) << r.err;
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  // An empty depth range.
  r = RunCommand(Stage("benthic-match", p, "--min-depth 3 --max-depth 2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("depth range"), std::string::npos) << r.err;
  EXPECT_EQ(Database::Open(DatabasePathOf(p)).CountRows("matches"), 0);
  // An image the photometric check must read has gone: exit 2 naming it, nothing stored.
  const std::string gone = p + "/images/colour/left/0003.png";
  fs::rename(gone, gone + ".away");
  r = RunCommand(Stage("benthic-match", p));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("left/0003.png: no such image file"), std::string::npos) << r.err;
  EXPECT_EQ(Database::Open(DatabasePathOf(p)).CountRows("two_view_geometries"), 0);
  fs::rename(gone + ".away", gone);
  // Stereo asked for in a mono project.
  const std::string mono = scratch_ / "mono";
  ASSERT_EQ(RunCommand(Quote(Tool("benthic-init")) + " --progress none --project " + Quote(mono) +
                       " --images " + Quote(survey_ + "/left"))
                .exit_code,
            0);
  ASSERT_EQ(RunCommand(Stage("benthic-features", mono)).exit_code, 0);
  r = RunCommand(Stage("benthic-match", mono, "--stereo"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("stereo project"), std::string::npos) << r.err;
  EXPECT_EQ(Database::Open(DatabasePathOf(mono)).CountRows("matches"), 0);
  // The mono project matches in mono mode.
  r = RunCommand(Stage("benthic-match", mono));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Database::Open(DatabasePathOf(mono)).CountRows("two_view_geometries"), 66);
  // A project that is not one.
  r = RunCommand(Stage("benthic-features", scratch_ / "nowhere"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
}


// Issue 23, item 15: a fixed contrast threshold of 0.04 (the default before) found a median of
// 187 features in the low-cost rig's 676 x 381 images (the size of 640 x 360 video), too few for
// benthic-sfm to register more than 2 of 8 frames (benchmarks/features/RESULTS.md); the default
// threshold now adapts per image until --target-features are found.
TEST(FeaturesCli, DefaultThresholdAdaptsToSmallImages) {
  ScratchDir scratch;
  const std::string survey = scratch / "survey", p = scratch / "p";
  ASSERT_EQ(RunCommand(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig "
                       "lowcost --frames 2 --out " + Quote(survey)).exit_code, 0);
  ASSERT_EQ(RunCommand(InitStereo(p, survey)).exit_code, 0);
  ASSERT_EQ(RunCommand(Stage("benthic-colour", p)).exit_code, 0);
  const auto median = [&](const std::string& options) {
    const CommandResult r = RunCommand(Stage("benthic-features", p, "--force " + options));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("contrast threshold"), std::string::npos) << r.err;  // what it used
    std::vector<int> rows;
    Database db = Database::Open(DatabasePathOf(p));
    for (const auto& image : db.ReadImages()) rows.push_back(db.ReadKeypoints(image.image_id)->rows);
    std::sort(rows.begin(), rows.end());
    return rows[rows.size() / 2];
  };
  const int fixed = median("--contrast-threshold 0.04");
  const int adaptive = median("");
  EXPECT_LT(fixed, 250) << "the fixed threshold found enough: the test no longer shows the case";
  EXPECT_GE(adaptive, SiftOptions{}.target_features) << adaptive << " against " << fixed << " at 0.04";
  EXPECT_GE(median("--target-features 1500"), 1500);
}


// Issue 23, item 16: the stereo filters' pixel limits were sized for images up to 1360 px
// wide; on a real 5-megapixel pair they kept 0 to 2 of 200 matches. Here a real pair, a strip of
// Middlebury's Aloe (640 x 150 px) enlarged 4 times to 2560 x 600 (blurred per pixel as large
// real images are), at which the limits scale by 2560 / 1360 = 1.88. Measured: the former pixel
// limits keep 127 matches, the scaled ones 259 (benchmarks/matching/run_limits.sh, whose strip
// oiiotool enlarges: 83 and 209 of 623, within 1 px of the ground truth 28 % and 49 %). A frame
// whose filters drop nearly all says which.
TEST(MatchRealPair, StereoLimitsScaleWithTheImageAndNameTheFilterThatDropsNearlyAll) {
  BENTHIC_REQUIRE_SHARED_DATA(aloe, "middlebury-aloe");
  ScratchDir scratch;
  const std::string survey = scratch / "survey", p = scratch / "p";
  for (const auto& [side, file] : {std::pair{"left", "aloeL.jpg"}, std::pair{"right", "aloeR.jpg"}}) {
    const cv::Mat strip = cv::imread(aloe + "/" + file)(cv::Rect(300, 400, 640, 150));
    cv::Mat large;
    cv::resize(strip, large, cv::Size(), 4, 4, cv::INTER_CUBIC);
    fs::create_directories(survey + "/" + side);
    ASSERT_TRUE(cv::imwrite(survey + "/" + side + "/0001.png", large));
  }
  // A rectified pinhole rig, as benchmarks/matching/run.sh gives Middlebury (f = 1000 px at the
  // original size), b = 0.1 m.
  const std::string k = "[ 4000., 0., 1280., 0., 4000., 300., 0., 0., 1. ]";
  const auto matrix = [](const std::string& name, int rows, int cols, const std::string& data) {
    return name + ": !!opencv-matrix\n   rows: " + std::to_string(rows) + "\n   cols: " +
           std::to_string(cols) + "\n   dt: d\n   data: " + data + "\n";
  };
  WriteTextFile(survey + "/calibration.yaml",
                "%YAML:1.0\n---\nimage_width: 2560\nimage_height: 600\n" + matrix("K1", 3, 3, k) +
                    matrix("D1", 1, 5, "[ 0., 0., 0., 0., 0. ]") + matrix("K2", 3, 3, k) +
                    matrix("D2", 1, 5, "[ 0., 0., 0., 0., 0. ]") +
                    matrix("R", 3, 3, "[ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]") +
                    matrix("T", 3, 1, "[ -0.1, 0., 0. ]"));
  ASSERT_EQ(RunCommand(InitStereo(p, survey)).exit_code, 0);
  ASSERT_EQ(RunCommand(Stage("benthic-features", p)).exit_code, 0);
  const auto kept = [&](const std::string& options, std::string* log = nullptr) {
    const CommandResult r =
        RunCommand(Stage("benthic-match", p, "--force --min-depth 0.3 --max-depth 5 " + options));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (log) *log = r.err;
    Database db = Database::Open(DatabasePathOf(p));
    const FrameRow frame = db.ReadFrames().at(0);
    return db.ReadTwoViewGeometry(frame.left_image_id, frame.right_image_id)->inliers.size();
  };
  std::string log;
  const std::size_t scaled = kept("", &log);
  EXPECT_NE(log.find("stereo limits for 2560 x 600 images (1.88 x those for 1360 px): "
                     "--max-scale 15.1 px, --gradient-radius 151 px, --photometric-radius 4 px, "
                     "--photometric-max-offset 0.94 px"),
            std::string::npos) << log;
  const std::size_t fixed =
      kept("--max-scale 8 --gradient-radius 80 --photometric-radius 2 --photometric-max-offset 0.5");
  std::printf("stereo matches kept: %zu with the former pixel limits, %zu scaled\n", fixed, scaled);
  EXPECT_GT(scaled, 220u) << scaled << " against " << fixed;
  EXPECT_LT(fixed, 170u);
  EXPECT_LT(kept("--max-scale 3", &log), 50u);
  EXPECT_NE(log.find("[warning] match: frame 1: the stereo filters kept"), std::string::npos) << log;
  const std::size_t dropped = log.find("matches: dropped ");
  ASSERT_NE(dropped, std::string::npos) << log;
  const std::size_t by = log.find(" by ", dropped);
  EXPECT_EQ(log.substr(by, 24), " by --max-scale (3.0 px)") << log;  // the most, first
}

}  // namespace
}  // namespace benthic
