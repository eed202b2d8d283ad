// benthic-mesh on the smallest synthetic survey through benthic-mvs, as a user runs it: the mesh
// against the true surface (benthic-eval), Open3D reading it, the stage record, rerun and
// --force, a killed run, and bad input.
#include <gtest/gtest.h>

#include <open3d/io/TriangleMeshIO.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "benthic/core/project.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

std::vector<StageRunRow> MeshRuns(const std::string& project) {
  std::vector<StageRunRow> runs;
  for (StageRunRow& row : Project::Open(project).Db().ReadStageRuns()) {
    if (row.stage == "mesh") runs.push_back(std::move(row));
  }
  return runs;
}

// One survey for the suite (as mvs_cli_test.cc's): 8 frames of the tank at 340 x 256 through
// benthic-mvs, then one benthic-mesh run with the default options. The other tests run on copies
// at --depth 7 (a few seconds a run).
class MeshCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    project_ = *dir_ / "project";
    RunOk(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig highend --scale 0.25 "
          "--frames 8 --out " + Quote(survey_));
    RunOk(InitStereo(project_, survey_));
    RunOk(Stage("benthic-colour", project_));
    RunOk(Stage("benthic-features", project_));
    RunOk(Stage("benthic-match", project_, "--pairs sequential --overlap 4"));
    RunOk(Stage("benthic-sfm", project_));
    RunOk(Stage("benthic-mvs", project_));
    const CommandResult r = RunCommand(Stage("benthic-mesh", project_));
    first_log_ = r.err;
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }

  std::string Copy(const std::string& name) {
    const std::string p = scratch_ / name;
    fs::copy(project_, p, fs::copy_options::recursive);
    return p;
  }

  // benthic-eval of `project`'s mesh against the survey's true surface, aligned by the poses, on
  // the part the cameras saw: its metrics.json (the distances printed, labelled `label`).
  nlohmann::json AgainstTheTruth(const std::string& project, const std::string& label) {
    const std::string out = scratch_ / ("eval-" + label);
    RunOk(Quote(Tool("benthic-eval")) + " --progress none --model " +
          Quote(project + "/mesh/mesh.ply") + " --gt " + Quote(survey_ + "/gt/mesh.ply") +
          " --init poses --model-poses " + Quote(project + "/dense/sparse/images.txt") +
          " --gt-visible --out " + Quote(out));
    nlohmann::json m = nlohmann::json::parse(ReadTextFile(out + "/metrics.json"));
    const nlohmann::json& to_gt = m["model_to_gt"];
    std::printf("%s: median %.4f m, mean %.4f m, p95 %.4f m, max %.4f m\n", label.c_str(),
                to_gt["median"].get<double>(), to_gt["mean"].get<double>(),
                to_gt["p95"].get<double>(), to_gt["max"].get<double>());
    return m;
  }

  static ScratchDir* dir_;
  static std::string survey_, project_, first_log_;
  ScratchDir scratch_;
};
ScratchDir* MeshCli::dir_ = nullptr;
std::string MeshCli::survey_, MeshCli::project_, MeshCli::first_log_;

TEST_F(MeshCli, TheMeshOfTheDenseCloudLiesOnTheTrueSurface) {
  const std::string mesh_path = project_ + "/mesh/mesh.ply";
  const TriangleMesh mesh = ReadMeshPly(mesh_path);
  ASSERT_GT(mesh.faces.size(), 20000u) << first_log_;
  EXPECT_TRUE(mesh.HasNormals() && mesh.HasColour() && mesh.HasConfidences());
  const std::vector<StageRunRow> runs = MeshRuns(project_);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].outcome, "success");
  EXPECT_NE(runs[0].message.find("poisson: "), std::string::npos) << runs[0].message;
  EXPECT_NE(runs[0].message.find("wrote " + std::to_string(mesh.vertices.size()) + " vertices, " +
                                 std::to_string(mesh.faces.size()) + " faces"),
            std::string::npos) << runs[0].message;
  const nlohmann::json m = AgainstTheTruth(project_, "poisson");
  const nlohmann::json& to_gt = m["model_to_gt"];
  // Measured: median 3.5 mm, mean 11.7 mm at depth 10 (the fused cloud itself: median 2.6 mm, mean 10.8 mm,
  // mvs_cli_test.cc; its few far outliers over the plain floor keep a little surface near them).
  EXPECT_LT(to_gt["median"].get<double>(), 0.005) << m.dump(2);
  EXPECT_LT(to_gt["mean"].get<double>(), 0.02) << m.dump(2);
}

// FSSR on the same dense cloud (benthic-mvs's per-point scales): open, on the true surface.
TEST_F(MeshCli, FssrOfTheDenseCloudLiesOnTheTrueSurface) {
  const std::string p = Copy("fssr");
  const CommandResult r = RunCommand(Stage("benthic-mesh", p, "--method fssr --force"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("mesh: fssr: "), std::string::npos) << r.err;
  const TriangleMesh mesh = ReadMeshPly(p + "/mesh/mesh.ply");
  ASSERT_GT(mesh.faces.size(), 20000u) << r.err;
  EXPECT_TRUE(mesh.HasNormals() && mesh.HasColour() && mesh.HasConfidences());
  const std::vector<StageRunRow> runs = MeshRuns(p);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NE(runs.back().message.find("fssr: "), std::string::npos) << runs.back().message;
  const nlohmann::json m = AgainstTheTruth(p, "fssr");
  const nlohmann::json& to_gt = m["model_to_gt"];
  // The same bounds as Poisson's on this cloud (above).
  EXPECT_LT(to_gt["median"].get<double>(), 0.005) << m.dump(2);
  EXPECT_LT(to_gt["mean"].get<double>(), 0.02) << m.dump(2);
}

TEST_F(MeshCli, Open3DReadsTheMesh) {
  open3d::geometry::TriangleMesh mesh;
  ASSERT_TRUE(open3d::io::ReadTriangleMesh(project_ + "/mesh/mesh.ply", mesh));
  const TriangleMesh ours = ReadMeshPly(project_ + "/mesh/mesh.ply");
  EXPECT_EQ(mesh.vertices_.size(), ours.vertices.size());
  EXPECT_EQ(mesh.triangles_.size(), ours.faces.size());
  EXPECT_TRUE(mesh.HasVertexNormals());
  EXPECT_TRUE(mesh.HasVertexColors());
  EXPECT_NEAR((mesh.vertices_[7] - ours.vertices[7]).norm(), 0, 1e-6);
}

TEST_F(MeshCli, RerunKeepsTheMeshAndForceRedoesIt) {
  const std::string p = Copy("p");  // a copy's cloud is a new file: its first run meshes it
  ASSERT_EQ(RunCommand(Stage("benthic-mesh", p, "--depth 7")).exit_code, 0);
  ASSERT_EQ(MeshRuns(p).size(), 2u);
  const std::string before = ReadTextFile(p + "/mesh/mesh.ply");
  CommandResult r = RunCommand(Stage("benthic-mesh", p, "--depth 7"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("is up to date"), std::string::npos) << r.err;
  EXPECT_EQ(MeshRuns(p).size(), 2u);
  EXPECT_TRUE(ReadTextFile(p + "/mesh/mesh.ply") == before);
  r = RunCommand(Stage("benthic-mesh", p, "--depth 7 --force"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(MeshRuns(p).size(), 3u);
  // Another option redoes it too: a face budget.
  r = RunCommand(Stage("benthic-mesh", p, "--depth 7 --faces 5000"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LE(ReadMeshPly(p + "/mesh/mesh.ply").faces.size(), 5000u);
  EXPECT_NE(MeshRuns(p).back().message.find("decimated from"), std::string::npos);
}

TEST_F(MeshCli, AKilledRunLeavesACompleteMeshOrNone) {
  const std::string p = Copy("p");
  fs::remove_all(p + "/mesh");
  RunAndKill({Tool("benthic-mesh"), "--progress", "none", "--project", p, "--depth", "7"},
             std::chrono::milliseconds(1500));
  // The mesh is whole or absent (a partial file is a temporary beside it, never mesh.ply).
  if (fs::exists(p + "/mesh/mesh.ply")) {
    EXPECT_GT(ReadMeshPly(p + "/mesh/mesh.ply").faces.size(), 0u);
  }
  RunOk(Stage("benthic-mesh", p, "--depth 7"));
  EXPECT_GT(ReadMeshPly(p + "/mesh/mesh.ply").faces.size(), 5000u);
  // The rerun removed the killed run's temporary file.
  EXPECT_EQ(FileNames(p + "/mesh"), std::set<std::string>{"mesh.ply"});
}

TEST_F(MeshCli, ACloudWithoutScalesGetsThemFromItsSpacing) {
  PointCloud cloud = ReadPointCloud(project_ + "/dense/fused.ply");
  cloud.scales.clear();
  cloud.view_offsets.clear();
  cloud.view_indices.clear();
  const std::string colmap_like = scratch_ / "colmap-fused.ply";
  WritePointCloud(colmap_like, cloud);
  const std::string p = Copy("p");
  const CommandResult r =
      RunCommand(Stage("benthic-mesh", p, "--depth 7 --points " + Quote(colmap_like)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(colmap_like + " has no per-point scale"), std::string::npos) << r.err;
  EXPECT_NE(MeshRuns(p).back().message.find("scales from the neighbour spacing"), std::string::npos);
}

TEST_F(MeshCli, BadInputIsRefusedNamingItAndNothingIsWritten) {
  const std::string p = Copy("p");
  const std::string before = ReadTextFile(p + "/mesh/mesh.ply");
  PointCloud bare = ReadPointCloud(project_ + "/dense/fused.ply");
  bare.normals.clear();
  bare.view_offsets.clear();
  bare.view_indices.clear();
  WritePointCloud(scratch_ / "bare.ply", bare);
  WritePointCloud(scratch_ / "empty.ply", PointCloud{});
  struct Case {
    std::string options, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--points " + Quote(scratch_ / "none.ply"), scratch_ / "none.ply: no such point cloud"},
           {"--points " + Quote(survey_ + "/gt/mesh.ply"), "gt/mesh.ply: a mesh"},
           {"--points " + Quote(scratch_ / "bare.ply"), "bare.ply: the points have no normals"},
           {"--points " + Quote(scratch_ / "empty.ply"), "empty.ply: the cloud has no points"},
           {"--trim-distance nan", "--trim-distance"},
           {"--depth 1", "--depth 1: must be 0 (automatic) or from 2"},
           {"--depth 17", "--depth"},
           {"--faces 2", "--faces 2"},
           {"--needle-ratio 0.6", "--needle-ratio"},
           {"--method fssr --scale-factor 0", "--scale-factor"},
           {"--method marching", "--method"}}) {
    const CommandResult r = RunCommand(Stage("benthic-mesh", p, c.options + " --force"));
    EXPECT_EQ(r.exit_code, 2) << c.options << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.options << "\n" << r.err;
  }
  EXPECT_TRUE(ReadTextFile(p + "/mesh/mesh.ply") == before);
  // No dense cloud: say what makes it.
  fs::remove(p + "/dense/fused.ply");
  const CommandResult r = RunCommand(Stage("benthic-mesh", p));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("dense/fused.ply: no such point cloud: run benthic-mvs first"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace benthic
