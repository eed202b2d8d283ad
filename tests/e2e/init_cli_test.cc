// benthic-init as a user runs it: real projects from image folders and calibration files, and
// every kind of bad input (exit code 2, the file named, nothing written or changed).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <sstream>
#include <nlohmann/json.hpp>

#include "benthic/core/database.h"
#include "benthic/core/project.h"
#include "benthic/core/project_lock.h"
#include "survey.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

class InitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    survey_ = dir_ / "survey";
    project_ = dir_ / "project";
    calibration_ = dir_ / "calib.yml";
    WriteSurveyImages(survey_, {});
    WriteTextFile(calibration_, CalibrationYaml({}));
  }

  CommandResult Init(const std::string& extra = "") {
    return RunCommand(InitCommand(project_, survey_, calibration_, extra));
  }

  // Runs a command that must fail as bad input: exit 2, `needle` in stderr, no project created
  // (or, when one existed, its database byte for byte unchanged).
  void ExpectBadInput(const std::string& command, const std::string& needle) {
    const std::string db = DatabasePathOf(project_);
    const bool existed = fs::exists(db);
    const std::string before = existed ? ReadTextFile(db) : "";
    const CommandResult r = RunCommand(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr lacks '" << needle << "':\n"
                                                     << r.err;
    if (existed) {
      EXPECT_EQ(ReadTextFile(db), before) << "the existing project was changed";
    } else {
      EXPECT_FALSE(fs::exists(project_)) << "a failed run left " << project_;
    }
    for (const auto& entry : fs::directory_iterator(dir_.Path())) {
      EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
          << "temporary left behind: " << entry.path();
    }
  }

  ScratchDir dir_;
  std::string survey_, project_, calibration_;
};

TEST_F(InitCli, CreatesAStereoProject) {
  const CommandResult r = Init();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Database db = Database::Open(DatabasePathOf(project_));
  EXPECT_EQ(db.IntegrityCheck(), "ok");
  EXPECT_EQ(db.Meta("mode"), "stereo");
  EXPECT_EQ(db.Meta("image_root"), fs::path(survey_).lexically_normal().string());

  const auto cameras = db.ReadCameras();
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].model_id, 4);  // OPENCV
  EXPECT_EQ(cameras[0].width, 64);
  ASSERT_EQ(cameras[0].params.size(), 8u);
  EXPECT_DOUBLE_EQ(cameras[0].params[0], 50.0);
  EXPECT_DOUBLE_EQ(cameras[0].params[2], 32.0);  // OpenCV cx 31.5 + 0.5
  EXPECT_DOUBLE_EQ(cameras[0].params[4], 0.01);
  EXPECT_TRUE(cameras[0].prior_focal_length);

  const auto images = db.ReadImages();
  ASSERT_EQ(images.size(), 8u);
  EXPECT_EQ(images[0].name, "cam0/img_0000.png");
  EXPECT_EQ(images[1].name, "cam1/img_0000.png");
  EXPECT_EQ(images[1].camera_id, cameras[1].camera_id);

  const auto frames = db.ReadFrames();
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[3].name, "3");
  EXPECT_EQ(frames[3].left_image_id, images[6].image_id);
  EXPECT_EQ(frames[3].right_image_id, images[7].image_id);

  const auto rigs = db.ReadRigs();
  ASSERT_EQ(rigs.size(), 1u);
  EXPECT_DOUBLE_EQ(rigs[0].baseline_m, 0.12);
  const auto rig_cameras = db.ReadRigCameras();
  ASSERT_EQ(rig_cameras.size(), 2u);
  EXPECT_EQ(rig_cameras[1].role, "right");
  EXPECT_DOUBLE_EQ(rig_cameras[1].sensor_from_rig_t[0], -0.12);

  const auto runs = db.ReadStageRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].stage, "init");
  EXPECT_EQ(runs[0].outcome, "success");
  EXPECT_FALSE(runs[0].ended_at.empty());
  EXPECT_EQ(runs[0].inputs_digest.rfind("fnv1a64:", 0), 0u);
  const auto options = nlohmann::json::parse(runs[0].options_json);
  EXPECT_EQ(options.at("translation-unit"), "m");
  EXPECT_EQ(options.at("calibration").at(0), calibration_);
}

TEST_F(InitCli, TranslationUnitMillimetres) {
  WriteTextFile(calibration_, CalibrationYaml({.t = "-120, 0, 0"}));
  ASSERT_EQ(Init("--translation-unit mm").exit_code, 0);
  EXPECT_DOUBLE_EQ(Database::Open(DatabasePathOf(project_)).ReadRigs()[0].baseline_m, 0.12);
}

// A calibration as OpenCV's stereoCalibrate leaves it, without the image size (refused with "no
// 'image_width'"), T measured in inches (no unit for it).
TEST_F(InitCli, CalibrationWithoutImageSizeAndInInches) {
  std::string yaml;
  std::istringstream lines(CalibrationYaml({}));
  for (std::string line; std::getline(lines, line);) {
    if (line.find("image_") == std::string::npos) yaml += line + "\n";
  }
  WriteTextFile(calibration_, yaml);
  const CommandResult r = Init("--translation-unit in");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no image size; taking 64 x 48 from the images"), std::string::npos) << r.err;
  Database db = Database::Open(DatabasePathOf(project_));
  EXPECT_EQ(db.ReadCameras()[0].width, 64);
  EXPECT_NEAR(db.ReadRigs()[0].baseline_m, 0.12 * 0.0254, 1e-12);
}

TEST_F(InitCli, OpenCvStereoSampleGlobs) {
  BENTHIC_REQUIRE_SHARED_DATA(data, "stereo-calib-opencv");
  // OpenCV's sample keeps intrinsics (M1 D1 M2 D2) and extrinsics in separate files: use its
  // intrinsics.yml as it is and add R, T and the image size in a second file.
  const std::string extrinsics = dir_ / "extrinsics.yml";
  WriteTextFile(extrinsics,
                "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                "   data: [ 1, 0, 0, 0, 1, 0, 0, 0, 1 ]\n"
                "T: [ -3.33, 0.04, -0.01 ]\n");
  const CommandResult r =
      RunCommand(Quote(Tool("benthic-init")) + " --project " + Quote(project_) + " --left " +
          Quote(data + "/left*.jpg") + " --right " + Quote(data + "/right*.jpg") +
          " --calibration " + Quote(data + "/intrinsics.yml") + " --calibration " +
          Quote(extrinsics) + " --translation-unit cm --verify full --progress none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Database db = Database::Open(DatabasePathOf(project_));
  const auto frames = db.ReadFrames();
  ASSERT_EQ(frames.size(), 13u);
  EXPECT_EQ(frames.front().name, "1");
  EXPECT_EQ(frames.back().name, "14");
  const auto images = db.ReadImages();
  ASSERT_EQ(images.size(), 26u);
  EXPECT_EQ(images[0].name, "left01.jpg");
  EXPECT_EQ(images[1].name, "right01.jpg");
  const auto cameras = db.ReadCameras();
  EXPECT_NEAR(cameras[0].params[0], 534.80326845051309, 1e-9);
  EXPECT_NEAR(cameras[1].params[2], 334.55744527912015 + 0.5, 1e-9);
  EXPECT_NEAR(cameras[0].params[4], 0.29589439552724328, 1e-12);
  EXPECT_NEAR(db.ReadRigs()[0].baseline_m, std::sqrt(3.33 * 3.33 + 0.04 * 0.04 + 0.01 * 0.01) / 100,
              1e-12);
}

TEST_F(InitCli, MonoProjectWithAndWithoutCalibration) {
  const std::string mono = Quote(Tool("benthic-init")) + " --project " + Quote(project_) +
                           " --images " + Quote(survey_ + "/cam0") + " --progress none";
  ASSERT_EQ(RunCommand(mono).exit_code, 0);
  {
    Database db = Database::Open(DatabasePathOf(project_));
    EXPECT_EQ(db.Meta("mode"), "mono");
    const auto cameras = db.ReadCameras();
    ASSERT_EQ(cameras.size(), 1u);
    EXPECT_DOUBLE_EQ(cameras[0].params[0], 1.2 * 64);  // COLMAP's initial guess
    EXPECT_FALSE(cameras[0].prior_focal_length);
    // benthic's own record of the guess, which benthic-sfm self-calibrates
    EXPECT_EQ(db.Meta("intrinsics." + std::to_string(cameras[0].camera_id.value)), "default");
    const auto frames = db.ReadFrames();
    ASSERT_EQ(frames.size(), 4u);
    EXPECT_FALSE(frames[0].right_image_id.Valid());
    EXPECT_FALSE(frames[0].rig_id.Valid());
    EXPECT_TRUE(db.ReadRigs().empty());
  }
  ASSERT_EQ(RunCommand(mono + " --force --calibration " + Quote(calibration_)).exit_code, 0);
  Database db = Database::Open(DatabasePathOf(project_));
  EXPECT_DOUBLE_EQ(db.ReadCameras()[0].params[0], 50.0);
  EXPECT_TRUE(db.ReadCameras()[0].prior_focal_length);
  EXPECT_EQ(db.Meta("intrinsics." + std::to_string(db.ReadCameras()[0].camera_id.value)),
            "calibration");
}

TEST_F(InitCli, ConfigFileAndFlagsShareKeys) {
  const std::string config = dir_ / "init.yaml";
  WriteTextFile(config, "left: " + survey_ + "/cam0\nright: " + survey_ +
                            "/cam1\ncalibration: [" + calibration_ +
                            "]\ntranslation-unit: mm\nprogress: none\n");
  // translation-unit: the flag wins over the config file.
  const CommandResult r = RunCommand(Quote(Tool("benthic-init")) + " --project " + Quote(project_) +
                              " --config " + Quote(config) + " --translation-unit m");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(Database::Open(DatabasePathOf(project_)).ReadRigs()[0].baseline_m, 0.12);

  const CommandResult dump =
      RunCommand(Quote(Tool("benthic-init")) + " --config " + Quote(config) + " --dump-config");
  ASSERT_EQ(dump.exit_code, 0) << dump.err;
  EXPECT_NE(dump.out.find("translation-unit: \"mm\""), std::string::npos) << dump.out;
  EXPECT_NE(dump.out.find("# unit of T in the calibration file"), std::string::npos) << dump.out;
}

TEST_F(InitCli, ProgressAsJsonLines) {
  const CommandResult r = Init("--progress jsonl");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int completed_steps = 0, count = 0;
  while (std::getline(lines, line)) {
    const auto event = nlohmann::json::parse(line);  // throws on a line that is not JSON
    EXPECT_EQ(event.at("stage"), "init");
    EXPECT_LE(event.at("done").get<int>(), event.at("total").get<int>());
    completed_steps += event.at("done") == event.at("total");
    ++count;
  }
  EXPECT_GE(count, 4);
  EXPECT_EQ(completed_steps, 2);  // read headers, write database
}

TEST_F(InitCli, HelpListsEveryOptionWithDefault) {
  const CommandResult r = RunCommand(Quote(Tool("benthic-init")) + " --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* option :
       {"--project", "--config", "--threads INT=0", "--force", "--progress", "--log-level",
        "--left", "--right", "--images", "--calibration", "--translation-unit TEXT:{m,cm,mm,in}=m",
        "--pair-regex", "--drop-unpaired", "--verify TEXT:{header,full}=header"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option << " missing from:\n" << r.out;
  }
}

TEST_F(InitCli, ExistingProjectNeedsForce) {
  ASSERT_EQ(Init().exit_code, 0);
  ExpectBadInput(InitCommand(project_, survey_, calibration_), "--force");
  // What the stages wrote from the old database goes with it (it was left, stale); other files
  // in the folder stay.
  for (const char* file : {"images/colour/cam0/img_0000.png", "sparse/images.txt",
                           "dense/fused.ply", "notes.txt", "logs/init.log",
                           "eval/benthic-run.key", "mine/eval/metrics.json"}) {
    WriteTextFile(project_ + "/" + file, "old");
  }
  ASSERT_EQ(Init("--force --translation-unit cm").exit_code, 0);
  EXPECT_DOUBLE_EQ(Database::Open(DatabasePathOf(project_)).ReadRigs()[0].baseline_m, 0.0012);
  for (const char* folder : {"images", "sparse", "dense", "eval"}) {
    EXPECT_FALSE(fs::exists(project_ + "/" + folder)) << folder;
  }
  EXPECT_TRUE(fs::exists(project_ + "/notes.txt"));
  EXPECT_TRUE(fs::exists(project_ + "/logs/init.log"));  // the history, and benthic-run's log
  EXPECT_TRUE(fs::exists(project_ + "/mine/eval/metrics.json"));
}

// Two runs at once: the second writer refuses (exit 2) and says who holds the project, where two
// benthic-init runs on one folder both exited 0 and the second replaced the first.
TEST_F(InitCli, ASecondWriterIsRefusedWhileTheFirstHoldsTheProject) {
  ASSERT_EQ(Init().exit_code, 0);
  const std::string before = ReadTextFile(DatabasePathOf(project_));
  {
    ProjectLock held(project_, "benthic-sfm", false);  // as a running benthic-sfm holds it
    const CommandResult r = Init("--force");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(project_ + ": the project is in use by benthic-sfm pid"),
              std::string::npos) << r.err;
    EXPECT_EQ(ReadTextFile(DatabasePathOf(project_)), before);
    const CommandResult colour = RunCommand(Stage("benthic-colour", project_));
    EXPECT_EQ(colour.exit_code, 2);
    EXPECT_NE(colour.err.find("in use by benthic-sfm"), std::string::npos) << colour.err;
  }
  EXPECT_EQ(Init("--force").exit_code, 0);  // released: the next run goes ahead
  // A new project's folder is locked too, and a failed run leaves none behind.
  ExpectBadInput(InitCommand(dir_ / "new", survey_ + "/nothing", calibration_), "nothing");
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

TEST_F(InitCli, NewerFormatVersionIsRefusedEvenWithForce) {
  ASSERT_EQ(Init().exit_code, 0);
  {
    Database db = Database::Open(DatabasePathOf(project_));
    db.SetMeta("format_version", std::to_string(kDatabaseFormatVersion + 1));
  }
  ExpectBadInput(InitCommand(project_, survey_, calibration_, "--force"), "newer");
}

TEST_F(InitCli, UnpairedImagesAreListedOrDropped) {
  WriteTestImage(survey_ + "/cam0/img_0099.png", 64, 48);
  ExpectBadInput(InitCommand(project_, survey_, calibration_), "img_0099.png");
  const CommandResult r = Init("--drop-unpaired");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("img_0099.png"), std::string::npos) << "the dropped image is not logged";
  EXPECT_EQ(Database::Open(DatabasePathOf(project_)).ReadFrames().size(), 4u);
}

// Names with spaces were accepted here and refused by benthic-sfm after the whole pipeline had
// run (COLMAP's images.txt cannot hold them): refused now, naming them; a root folder with a
// space is fine.
TEST_F(InitCli, ImageNamesWithSpacesAreRefusedUpFront) {
  WriteTestImage(dir_ / "my survey/a 1.png", 64, 48);
  WriteTestImage(dir_ / "my survey/b.png", 64, 48);
  const std::string init = Quote(Tool("benthic-init")) + " --progress none --project " +
                           Quote(project_) + " --images ";
  ExpectBadInput(init + Quote(dir_ / "my survey"), dir_ / "my survey/a 1.png");
  fs::rename(dir_ / "my survey/a 1.png", dir_ / "my survey/a_1.png");
  const CommandResult r = RunCommand(init + Quote(dir_ / "my survey"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(InitCli, FileThatIsNotAnImage) {
  WriteTextFile(survey_ + "/cam1/img_0002.png", "this is not a PNG");
  ExpectBadInput(InitCommand(project_, survey_, calibration_), "cam1/img_0002.png");
}

TEST_F(InitCli, TruncatedImageCaughtByFullVerify) {
  const std::string victim = survey_ + "/cam0/img_0001.jpg";
  WriteTestImage(victim, 64, 48, 5);
  for (int i = 0; i < 4; ++i) {  // the survey in JPEG
    fs::remove(survey_ + "/cam0/img_000" + std::to_string(i) + ".png");
    fs::remove(survey_ + "/cam1/img_000" + std::to_string(i) + ".png");
    WriteTestImage(survey_ + "/cam0/img_000" + std::to_string(i) + ".jpg", 64, 48, i);
    WriteTestImage(survey_ + "/cam1/img_000" + std::to_string(i) + ".jpg", 64, 48, i + 9);
  }
  const std::string bytes = ReadTextFile(victim);
  WriteTextFile(victim, bytes.substr(0, bytes.size() / 2));
  ExpectBadInput(InitCommand(project_, survey_, calibration_, "--verify full"), victim);
}

TEST_F(InitCli, ImageSizeDiffersFromCalibration) {
  WriteTestImage(survey_ + "/cam1/img_0003.png", 80, 48);
  ExpectBadInput(InitCommand(project_, survey_, calibration_), "cam1/img_0003.png is 80x48");
}

TEST_F(InitCli, SameImagesOnBothSides) {
  ExpectBadInput(Quote(Tool("benthic-init")) + " --project " + Quote(project_) + " --left " +
                     Quote(survey_ + "/cam0") + " --right " + Quote(survey_ + "/cam0") +
                     " --calibration " + Quote(calibration_),
                 "--left and --right both take");
}

TEST_F(InitCli, EmptyImageFolder) {
  fs::create_directories(dir_ / "empty");
  ExpectBadInput(Quote(Tool("benthic-init")) + " --project " + Quote(project_) + " --left " +
                     Quote(dir_ / "empty") + " --right " + Quote(survey_ + "/cam1") +
                     " --calibration " + Quote(calibration_),
                 dir_ / "empty");
}

TEST_F(InitCli, CalibrationMissingOrMalformed) {
  ExpectBadInput(InitCommand(project_, survey_, dir_ / "nope.yml"), dir_ / "nope.yml");
  WriteTextFile(calibration_, "%YAML:1.0\n---\nK1: [1, 2\n  garbage: : :\n");
  ExpectBadInput(InitCommand(project_, survey_, calibration_), calibration_);
  WriteTextFile(calibration_, "%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\n");
  ExpectBadInput(InitCommand(project_, survey_, calibration_), "'K1' or 'M1'");
}

TEST_F(InitCli, CalibrationValuesAreChecked) {
  const std::vector<std::pair<CalibrationSpec, std::string>> cases = {
      {{.fx = "0.0"}, "key 'K1': the focal lengths"},
      {{.fx = "-50.0"}, "key 'K1': the focal lengths fx = -50"},
      {{.d1 = "0.01, .nan, 0, 0, 0"}, "key 'D1' holds a non-finite value"},
      {{.d1 = "0.01, 0, 0, 0, 0, 0"}, "key 'D1' has 6 coefficients"},
      {{.r = "2, 0, 0, 0, 2, 0, 0, 0, 2"}, "key 'R' is not a rotation"},
      {{.r = "1, 0, 0, 0, 1, 0, 0, 0, -1"}, "key 'R' is not a rotation"},
      {{.t = "0, 0, 0"}, "key 'T': the baseline is zero"},
      {{.t = ".inf, 0, 0"}, "key 'T' holds a non-finite value"},
  };
  for (const auto& [spec, needle] : cases) {
    WriteTextFile(calibration_, CalibrationYaml(spec));
    SCOPED_TRACE(needle);
    ExpectBadInput(InitCommand(project_, survey_, calibration_), calibration_ + ": " + needle);
  }
}

TEST_F(InitCli, ProjectThatCannotBeWritten) {
  WriteTextFile(dir_ / "a-file", "x");
  const std::string inside_file = dir_ / "a-file/project";
  const CommandResult r = RunCommand(InitCommand(inside_file, survey_, calibration_));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(inside_file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(ReadTextFile(dir_ / "a-file"), "x");
  if (geteuid() != 0) {  // root writes through permission bits, so this case needs a user
    fs::create_directories(dir_ / "locked");
    fs::permissions(dir_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    const CommandResult locked = RunCommand(InitCommand(dir_ / "locked/p", survey_, calibration_));
    EXPECT_EQ(locked.exit_code, 1);  // the machine refuses: an environment error
    EXPECT_NE(locked.err.find("cannot write"), std::string::npos) << locked.err;
    EXPECT_EQ(locked.err.find("internal error"), std::string::npos) << locked.err;
    fs::permissions(dir_ / "locked", fs::perms::owner_all);
  }
}

TEST_F(InitCli, BadUsage) {
  const std::string init = Quote(Tool("benthic-init"));
  EXPECT_EQ(RunCommand(init + " --project p --left a").exit_code, 2);
  // Stereo without a calibration: the baseline (the scale) is unknown; mono is the way.
  const CommandResult uncalibrated = RunCommand(init + " --project p --left a --right b");
  EXPECT_EQ(uncalibrated.exit_code, 2);
  EXPECT_NE(uncalibrated.err.find("--calibration is required"), std::string::npos);
  EXPECT_NE(uncalibrated.err.find("--images"), std::string::npos) << uncalibrated.err;
  EXPECT_EQ(RunCommand(init + " --project p --images a --left b --right c").exit_code, 2);
  EXPECT_EQ(RunCommand(init + " --no-such-flag").exit_code, 2);
  const CommandResult missing = RunCommand(init + " --left a --right b --calibration c");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--project is required"), std::string::npos) << missing.err;
  const CommandResult unit = Init("--translation-unit inch");
  EXPECT_EQ(unit.exit_code, 2);
  EXPECT_NE(unit.err.find("inch"), std::string::npos) << unit.err;
  const std::string config = dir_ / "bad.yaml";
  WriteTextFile(config, "colour: yes\n");
  const CommandResult bad_key = Init("--config " + Quote(config));
  EXPECT_EQ(bad_key.exit_code, 2);
  EXPECT_NE(bad_key.err.find(config + ": unknown key 'colour'"), std::string::npos)
      << bad_key.err;
  EXPECT_FALSE(fs::exists(project_));
}

}  // namespace
}  // namespace benthic
