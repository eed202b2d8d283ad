// The real colmap program reads and extends a database written by benthic-init, and benthic
// reads back what colmap wrote.
#include <gtest/gtest.h>

#include <filesystem>

#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "survey.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

TEST(InitColmap, FeatureExtractorAddsKeypointsToOurImages) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed (tools/setup.sh installs it)";
  ScratchDir dir;
  const std::string survey = dir / "survey", project = dir / "project";
  WriteSurveyImages(survey, {.frames = 3, .width = 320, .height = 240, .extension = ".jpg"});
  WriteTextFile(dir / "calib.yml",
                CalibrationYaml({.width = 320, .height = 240, .fx = "300.0"}));
  const CommandResult init = RunCommand(InitCommand(project, survey, dir / "calib.yml"));
  ASSERT_EQ(init.exit_code, 0) << init.err;

  const std::string db_path = DatabasePathOf(project);
  const CommandResult colmap =
      RunCommand(Quote(Colmap()) + " feature_extractor --database_path " + Quote(db_path) +
          " --image_path " + Quote(survey) +
          " --SiftExtraction.use_gpu 0 --SiftExtraction.num_threads 2");
  ASSERT_EQ(colmap.exit_code, 0) << colmap.out << colmap.err;

  Database db = Database::Open(db_path);
  EXPECT_EQ(db.IntegrityCheck(), "ok");
  const auto images = db.ReadImages();
  ASSERT_EQ(images.size(), 6u) << "colmap added image rows instead of using benthic's";
  EXPECT_EQ(db.ReadCameras().size(), 2u) << "colmap added cameras instead of using benthic's";
  for (const auto& image : images) {
    const auto keypoints = db.ReadKeypoints(image.image_id);
    ASSERT_TRUE(keypoints.has_value()) << image.name;
    EXPECT_GT(keypoints->rows, 50) << image.name;
    EXPECT_EQ(keypoints->cols, 6);  // x, y and the affine shape a11 a12 a21 a22
    for (int i = 0; i < keypoints->rows; ++i) {
      const float x = keypoints->data[6 * i], y = keypoints->data[6 * i + 1];
      ASSERT_TRUE(x >= 0 && x <= 320 && y >= 0 && y <= 240) << image.name << " " << x << "," << y;
    }
    const auto descriptors = db.ReadDescriptors(image.image_id);
    ASSERT_TRUE(descriptors.has_value());
    EXPECT_EQ(descriptors->rows, keypoints->rows);
    EXPECT_EQ(descriptors->cols, 128);
  }
  // benthic's own tables survive colmap's writes.
  EXPECT_EQ(db.ReadFrames().size(), 3u);
  EXPECT_EQ(db.ReadRigs().size(), 1u);
  EXPECT_EQ(db.FormatVersion(), kDatabaseFormatVersion);
}

}  // namespace
}  // namespace benthic
