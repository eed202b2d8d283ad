// benthic-colour on real projects: a synthetic survey and the real underwater stills; bad
// images, grey images and an empty project.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

std::string Colour(const std::string& project, const std::string& extra = "") {
  return Quote(Tool("benthic-colour")) + " --progress none --project " + Quote(project) + " " +
         extra;
}

// A small synthetic stereo survey made into a project.
class ColourCli : public ::testing::Test {
 protected:
  void SetUp() override {
    survey_ = dir_ / "survey";
    project_ = dir_ / "project";
    ASSERT_EQ(RunCommand(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig "
                         "highend --scale 0.2 --frames 3 --out " + Quote(survey_))
                  .exit_code,
              0);
    ASSERT_EQ(RunCommand(Quote(Tool("benthic-init")) + " --progress none --project " +
                         Quote(project_) + " --left " + Quote(survey_ + "/left") + " --right " +
                         Quote(survey_ + "/right") + " --calibration " +
                         Quote(survey_ + "/calibration.yaml"))
                  .exit_code,
              0);
  }
  ScratchDir dir_;
  std::string survey_, project_;
};

cv::Scalar ChannelStd(const cv::Mat& image) {
  cv::Scalar mean, std;
  cv::meanStdDev(image, mean, std);
  return std;
}

int SiftCount(const cv::Mat& image) {
  std::vector<cv::KeyPoint> keypoints;
  cv::SIFT::create()->detect(image, keypoints);
  return static_cast<int>(keypoints.size());
}

TEST_F(ColourCli, CorrectsEveryImageAndRecordsIt) {
  const CommandResult r = RunCommand(Colour(project_));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Database db = Database::Open(DatabasePathOf(project_));
  const auto variants = db.ReadImageVariants("colour");
  ASSERT_EQ(variants.size(), 6u);
  EXPECT_EQ(variants[0].path, "images/colour/left/0000.png");
  const auto runs = db.ReadStageRuns();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].stage, "colour");
  EXPECT_EQ(runs[1].outcome, "success");
  EXPECT_EQ(variants[0].run_id, runs[1].run_id);
  for (const auto& v : variants) {
    const cv::Mat out = cv::imread(project_ + "/" + v.path);
    ASSERT_FALSE(out.empty()) << v.path;
    const cv::Scalar mean = cv::mean(out);
    // Greyworld: every channel at the target mean (0.5 of 255), up to clipping.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], 127.5, 0.05 * 127.5) << v.path << " " << c;
  }
  // The originals are untouched; the raw images had the cast.
  const cv::Mat raw = cv::imread(survey_ + "/left/0001.png");
  const cv::Scalar raw_mean = cv::mean(raw);
  EXPECT_LT(raw_mean[2], 0.8 * raw_mean[1]);  // BGR: red under green
  // A second run has nothing to do; --force redoes everything.
  const CommandResult again = RunCommand(Colour(project_));
  EXPECT_NE(again.err.find("6 image(s) already corrected"), std::string::npos) << again.err;
  EXPECT_EQ(RunCommand(Colour(project_, "--force --stats per-survey --robust")).exit_code, 0);
}

TEST_F(ColourCli, KeepsAtLeastAsManySiftFeatures) {
  ASSERT_EQ(RunCommand(Colour(project_)).exit_code, 0);
  for (const char* name : {"left/0000.png", "left/0001.png", "right/0002.png"}) {
    const int raw = SiftCount(cv::imread(survey_ + "/" + name, cv::IMREAD_GRAYSCALE));
    const int corrected =
        SiftCount(cv::imread(project_ + "/images/colour/" + name, cv::IMREAD_GRAYSCALE));
    EXPECT_GE(corrected, raw) << name;
  }
}

TEST_F(ColourCli, UnreadableImageStopsOrIsRecordedWithSkipBad) {
  const std::string victim = survey_ + "/right/0001.png";
  const std::string bytes = ReadTextFile(victim);
  WriteTextFile(victim, bytes.substr(0, bytes.size() / 3));
  const CommandResult r = RunCommand(Colour(project_));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(victim), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--skip-bad"), std::string::npos) << r.err;
  {
    Database db = Database::Open(DatabasePathOf(project_));
    EXPECT_EQ(db.ReadStageRuns().back().outcome, "bad-input");
    EXPECT_TRUE(db.ReadImageProblems().empty());
  }
  const CommandResult skip = RunCommand(Colour(project_, "--skip-bad"));
  ASSERT_EQ(skip.exit_code, 0) << skip.err;
  EXPECT_NE(skip.err.find(victim), std::string::npos) << "the warning names the file";
  Database db = Database::Open(DatabasePathOf(project_));
  const auto problems = db.ReadImageProblems();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(db.ReadImages()[problems[0].image_id.value - 1].name, "right/0001.png");
  EXPECT_EQ(db.ReadImageVariants("colour").size(), 5u);
}

// A copy is done only when a run with the same options made it from the same originals: a
// changed original, or other options, redo the copies (an original damaged since is then a bad
// image), where once the old copies were kept as done.
TEST_F(ColourCli, ChangedOriginalsOrOptionsRedoTheCopies) {
  ASSERT_EQ(RunCommand(Colour(project_, "--stats per-survey")).exit_code, 0);
  const CommandResult same = RunCommand(Colour(project_, "--stats per-survey"));
  EXPECT_NE(same.err.find("0 corrected, 6 already done, 0 bad"), std::string::npos) << same.err;
  const CommandResult other = RunCommand(Colour(project_, "--stats per-image"));
  EXPECT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(other.err.find("6 corrected, 0 already done, 0 bad"), std::string::npos) << other.err;
  const std::string victim = survey_ + "/left/0002.png";
  const std::string bytes = ReadTextFile(victim);
  WriteTextFile(victim, bytes.substr(0, bytes.size() / 3));
  const CommandResult r = RunCommand(Colour(project_, "--stats per-image"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(victim), std::string::npos) << r.err;
}

// The reproduction: a small tmpfs at images/colour/right fills up. The run fails (exit
// 1, naming the file and the reason), records only complete copies, and once there is room a
// rerun finishes the rest.
TEST_F(ColourCli, FullDiskFailsRecordsOnlyCompleteCopiesAndARerunFinishes) {
  const std::string right = project_ + "/images/colour/right";
  SmallFilesystem small(right, 100 * 1024);  // about one corrected image
  if (!small.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root): skipping";
  const CommandResult r = RunCommand(Colour(project_, "--threads 1"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(right), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  {
    Database db = Database::Open(DatabasePathOf(project_));
    EXPECT_EQ(db.ReadStageRuns().back().outcome, "failed");
    int recorded_right = 0;
    for (const auto& v : db.ReadImageVariants("colour")) {
      EXPECT_FALSE(cv::imread(project_ + "/" + v.path).empty()) << v.path << " is not complete";
      recorded_right += v.path.find("/right/") != std::string::npos;
    }
    EXPECT_LT(recorded_right, 3);
  }
  for (const auto& name : FileNames(right)) {
    EXPECT_FALSE(cv::imread(right + "/" + name).empty()) << name << " is left truncated";
  }
  small.Unmount();
  const CommandResult again = RunCommand(Colour(project_));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  Database db = Database::Open(DatabasePathOf(project_));
  ASSERT_EQ(db.ReadImageVariants("colour").size(), 6u);
  for (const auto& v : db.ReadImageVariants("colour")) {
    EXPECT_FALSE(cv::imread(project_ + "/" + v.path).empty()) << v.path;
  }
}

// The reproduction: an image replaced after benthic-init by one of another size passed
// colour and features with exit 0, keypoints outside the camera. Each refuses it by name before
// recording a run.
TEST(ColourCliBadInput, ImageReplacedByOneOfAnotherSize) {
  ScratchDir dir;
  for (int i = 0; i < 3; ++i) WriteTestImage(dir / ("images/" + std::to_string(i) + ".png"), 64, 48, i);
  ASSERT_EQ(RunCommand(Quote(Tool("benthic-init")) + " --progress none --project " +
                       Quote(dir / "p") + " --images " + Quote(dir / "images"))
                .exit_code,
            0);
  WriteTestImage(dir / "images/1.png", 96, 48, 1);
  for (const char* tool : {"benthic-colour", "benthic-features"}) {
    const CommandResult r = RunCommand(Stage(tool, dir / "p"));
    EXPECT_EQ(r.exit_code, 2) << tool;
    EXPECT_NE(r.err.find(dir / "images/1.png: the image is 96 x 48 pixels but its camera"),
              std::string::npos) << tool << ": " << r.err;
  }
  Database db = Database::Open(DatabasePathOf(dir / "p"));
  EXPECT_EQ(db.ReadStageRuns().size(), 1u);  // benthic-init's only
  EXPECT_EQ(db.CountRows("keypoints"), 0);
}

// A read-only project is the machine's refusal, not bad input and not a bug: exit 1 with the
// system's reason, never "internal error" (which the docs keep for bugs).
TEST(ColourCliEnvironment, ReadOnlyProjectIsAPlainFailure) {
  ScratchDir dir;
  for (int i = 0; i < 2; ++i) WriteTestImage(dir / ("images/" + std::to_string(i) + ".png"), 64, 48, i);
  SmallFilesystem small(dir / "p", 4 << 20);
  if (!small.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root): skipping";
  ASSERT_EQ(RunCommand(Quote(Tool("benthic-init")) + " --progress none --project " +
                       Quote(dir / "p") + " --images " + Quote(dir / "images"))
                .exit_code,
            0);
  ASSERT_TRUE(small.MakeReadOnly());
  for (const char* tool : {"benthic-colour", "benthic-features"}) {
    const CommandResult r = RunCommand(Stage(tool, dir / "p"));
    EXPECT_EQ(r.exit_code, 1) << tool << ": " << r.err;
    EXPECT_TRUE(r.err.find("Read-only file system") != std::string::npos ||
                r.err.find("readonly database") != std::string::npos)
        << tool << ": " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << tool << ": " << r.err;
  }
}

TEST(ColourCliBadInput, GreyImagesAndEmptyProjects) {
  ScratchDir dir;
  // A mono project of grey images.
  cv::Mat grey(32, 32, CV_8UC1, cv::Scalar(80));
  fs::create_directories(dir / "grey");
  cv::imwrite(dir / "grey/g1.png", grey);
  ASSERT_EQ(RunCommand(Quote(Tool("benthic-init")) + " --progress none --project " +
                       Quote(dir / "p") + " --images " + Quote(dir / "grey"))
                .exit_code,
            0);
  const CommandResult r = RunCommand(Colour(dir / "p"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir / "grey/g1.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("grey image"), std::string::npos) << r.err;
  // A project without images.
  fs::create_directories(dir / "empty");
  { Database::Create(DatabasePathOf(dir / "empty")).SetMeta("image_root", dir.Path()); }
  const CommandResult empty = RunCommand(Colour(dir / "empty"));
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("no images"), std::string::npos) << empty.err;
  // Not a project, and bad options.
  EXPECT_EQ(RunCommand(Colour(dir / "nothing")).exit_code, 2);
  const CommandResult option = RunCommand(Colour(dir / "p", "--target-std 3"));
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_NE(option.err.find("--target-std"), std::string::npos) << option.err;
}

TEST(ColourCliRealData, UnderwaterStillsLoseTheirCast) {
  BENTHIC_REQUIRE_SHARED_DATA(stills, "underwater-stills");
  ScratchDir dir;
  ASSERT_EQ(RunCommand(Quote(Tool("benthic-init")) + " --progress none --project " +
                       Quote(dir / "p") + " --images " + Quote(stills))
                .exit_code,
            0);
  const CommandResult r = RunCommand(Colour(dir / "p"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int raw_features = 0, corrected_features = 0, images = 0;
  for (const auto& entry : fs::directory_iterator(stills)) {
    const std::string name = entry.path().filename().string();
    const cv::Mat raw = cv::imread(entry.path().string());
    const cv::Mat out = cv::imread(dir / ("p/images/colour/" + name));
    ASSERT_FALSE(out.empty()) << name;
    const cv::Scalar mean = cv::mean(out);
    const double grand = (mean[0] + mean[1] + mean[2]) / 3;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], grand, 0.05 * grand) << name << " " << c;
    const cv::Scalar before = ChannelStd(raw), after = ChannelStd(out);
    EXPECT_GT(after[0] + after[1] + after[2], before[0] + before[1] + before[2]) << name;
    cv::Mat raw_grey, out_grey;
    cv::cvtColor(raw, raw_grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(out, out_grey, cv::COLOR_BGR2GRAY);
    raw_features += SiftCount(raw_grey);
    corrected_features += SiftCount(out_grey);
    ++images;
  }
  EXPECT_EQ(images, 23);
  EXPECT_GE(corrected_features, raw_features);
}

}  // namespace
}  // namespace benthic
