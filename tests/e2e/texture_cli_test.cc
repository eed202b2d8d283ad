// benthic-texture on the smallest synthetic survey, as a user runs it: the plane scene with its
// true mesh and poses (model/true_model.h), the output files, the stage record, a rerun that
// finds it up to date, a killed run, and bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "benthic/core/project.h"
#include "benthic/geometry/obj.h"
#include "benthic/model/colmap_model.h"
#include "benthic/model/poses_file.h"
#include "benthic/model/true_model.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

// One survey for the suite: the plane scene, 4 frames at 170 x 128, made into a project whose
// sparse model holds the true cameras.
class TextureCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    project_ = *dir_ / "project";
    RunOk(Quote(Tool("benthic-synth")) + " --progress none --scene plane --rig highend "
          "--scale 0.125 --frames 4 --out " + Quote(survey_));
    RunOk(InitStereo(project_, survey_));
    const Project project = Project::Open(project_);
    WriteColmapTextModel(project_ + "/sparse", TruePoseModel(project, survey_));
    const CommandResult r = RunCommand(Texture(project_));
    first_log_ = r.err;
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::string Texture(const std::string& project, const std::string& extra = "") {
    return Stage("benthic-texture", project, "--mesh " + Quote(survey_ + "/gt/mesh.ply") + " " + extra);
  }
  std::string Copy(const std::string& name) {
    const std::string p = scratch_ / name;
    fs::copy(project_, p, fs::copy_options::recursive);
    fs::remove_all(p + "/texture");
    return p;
  }

  static ScratchDir* dir_;
  static std::string survey_, project_, first_log_;
  ScratchDir scratch_;
};
ScratchDir* TextureCli::dir_ = nullptr;
std::string TextureCli::survey_, TextureCli::project_, TextureCli::first_log_;

TEST_F(TextureCli, WritesTheTexturedMeshAndRecordsTheRun) {
  const std::string out = project_ + "/texture";
  for (const char* f : {"mesh.obj", "mesh.mtl", "mesh_0.png", "mesh-colours.ply", "report.json"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  const TriangleMesh textured = ReadObj(out + "/mesh.obj");
  const TriangleMesh truth = ReadMeshPly(survey_ + "/gt/mesh.ply");
  EXPECT_EQ(textured.faces.size(), truth.faces.size());
  ASSERT_TRUE(textured.HasUvs());
  // One texture, and the grey material of the faces no view saw (the board's edge).
  ASSERT_EQ(textured.materials.size(), 2u);
  for (const Material& m : textured.materials) {
    EXPECT_EQ(m.diffuse_map, m.name == "untextured" ? "" : "mesh_0.png") << m.name;
  }
  for (const Eigen::Vector2f& uv : textured.uvs) {
    ASSERT_TRUE(uv.minCoeff() >= 0 && uv.maxCoeff() <= 1) << uv.transpose();
  }
  std::ifstream in(out + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["format"], "benthic-texture-report");
  EXPECT_GT(report["textured_faces"].get<int>(), 0);
  bool recorded = false;
  for (const StageRunRow& run : Project::Open(project_).Db().ReadStageRuns()) {
    recorded |= run.stage == "texture" && run.outcome == "success";
  }
  EXPECT_TRUE(recorded);
  for (const auto& entry : fs::directory_iterator(project_)) {
    EXPECT_EQ(entry.path().filename().string().find(".texture."), std::string::npos)
        << "left behind: " << entry.path();
  }
}

TEST_F(TextureCli, TheTrueModelPosesEveryImageAsTheSurveyDid) {
  const Reconstruction model = ReadColmapModel(project_ + "/sparse");
  const std::vector<Rigid3d> poses = ReadSynthPoses(survey_ + "/gt/poses.txt");
  ASSERT_EQ(model.images.size(), 8u);
  ASSERT_EQ(model.frames.size(), 4u);
  for (const auto& [id, frame] : model.frames) {
    const ModelImage& left = model.images.at(frame.left_image_id);
    const int number = std::stoi(fs::path(left.name).stem().string());
    EXPECT_LT((left.cam_from_world.translation - poses[number].translation).norm(), 1e-12);
    EXPECT_LT(left.cam_from_world.rotation.angularDistance(poses[number].rotation), 1e-12);
    EXPECT_EQ(model.images.at(frame.right_image_id).name, "right/" + fs::path(left.name).filename().string());
  }
}

TEST_F(TextureCli, ARerunWithTheSameInputsIsUpToDateAndForceRedoesIt) {
  const auto stamp = fs::last_write_time(project_ + "/texture/mesh.obj");
  const CommandResult again = RunCommand(Texture(project_));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("is up to date"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(project_ + "/texture/mesh.obj"), stamp);
}

TEST_F(TextureCli, AKilledRunLeavesTheOldOutputOrTheNewOneWhole) {
  const std::string p = Copy("killed");
  const std::vector<std::string> args = {Tool("benthic-texture"), "--project", p, "--mesh",
                                         survey_ + "/gt/mesh.ply", "--progress", "none",
                                         "--force"};
  for (int delay_ms : {20, 80, 200, 400}) {
    RunAndKill(args, std::chrono::milliseconds(delay_ms));
    if (fs::exists(p + "/texture")) {
      for (const char* f : {"mesh.obj", "mesh.mtl", "mesh_0.png", "mesh-colours.ply", "report.json"}) {
        EXPECT_TRUE(fs::exists(p + "/texture/" + f)) << "after " << delay_ms << " ms: " << f;
      }
    }
  }
  RunOk(Texture(p, "--force"));
  for (const auto& entry : fs::directory_iterator(p)) {
    EXPECT_EQ(entry.path().filename().string().find(".texture."), std::string::npos)
        << "left behind: " << entry.path();
  }
}

TEST_F(TextureCli, BadInputNamesTheFileOrOption) {
  const std::string p = Copy("bad");
  const auto expect_bad = [&](const std::string& command, const std::string& says) {
    const CommandResult r = RunCommand(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(p + "/texture")) << command;
  };
  // A point cloud (the mesh without its faces).
  TriangleMesh cloud = ReadMeshPly(survey_ + "/gt/mesh.ply");
  cloud.faces.clear();
  WriteMeshPly(scratch_ / "cloud.ply", cloud);
  expect_bad(Stage("benthic-texture", p, "--mesh " + Quote(scratch_ / "cloud.ply")),
             "cloud.ply: the mesh has no faces");
  // The mesh 100 m away from every camera.
  TriangleMesh far = ReadMeshPly(survey_ + "/gt/mesh.ply");
  for (Eigen::Vector3d& v : far.vertices) v.x() += 100;
  WriteMeshPly(scratch_ / "far.ply", far);
  expect_bad(Stage("benthic-texture", p, "--mesh " + Quote(scratch_ / "far.ply")),
             "far.ply: none of the mesh's");
  expect_bad(Stage("benthic-texture", p, "--mesh " + Quote(scratch_ / "missing.ply")),
             "missing.ply: the mesh is missing");
  expect_bad(Texture(p, "--max-texture-size 16"), "--max-texture-size 16");
  expect_bad(Texture(p, "--smoothness nan"), "--smoothness");
  expect_bad(Texture(p, "--water model --attenuation 0.3,nan,0.1"), "--attenuation");
  // A model image whose file is gone.
  fs::rename(survey_ + "/left/0001.png", scratch_ / "moved.png");
  expect_bad(Texture(p), "0001.png: image left/0001.png of the sparse model is missing");
  fs::rename(scratch_ / "moved.png", survey_ + "/left/0001.png");
}

}  // namespace
}  // namespace benthic
