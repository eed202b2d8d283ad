// benthic-mvs on a small synthetic survey, as a user runs it: depth maps against the true depths,
// the fused cloud against the true surface, the real colmap reading the workspace, resuming,
// sharding with --image-range, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "benthic/core/project.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/image/colmap_depth_map.h"
#include "benthic/image/depth_map.h"
#include "benthic/mvs/depth_accuracy.h"
#include "benthic/mvs/workspace.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

// One survey for the suite: 8 frames of the tank at 340 x 256, through sfm and one mvs run.
class MvsCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    survey_ = *dir_ / "survey";
    sparse_ = *dir_ / "sparse-only";
    dense_ = *dir_ / "dense";
    RunOk(Quote(Tool("benthic-synth")) + " --progress none --scene tank --rig highend --scale 0.25 "
          "--frames 8 --out " + Quote(survey_));
    RunOk(InitStereo(sparse_, survey_));
    RunOk(Stage("benthic-colour", sparse_));
    RunOk(Stage("benthic-features", sparse_));
    RunOk(Stage("benthic-match", sparse_, "--pairs sequential --overlap 4"));
    RunOk(Stage("benthic-sfm", sparse_));
    fs::copy(sparse_, dense_, fs::copy_options::recursive);
    const CommandResult r = RunCommand(Stage("benthic-mvs", dense_));
    first_log_ = r.err;
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }

  std::string Copy(const std::string& from, const std::string& name) {
    const std::string p = scratch_ / name;
    fs::copy(from, p, fs::copy_options::recursive);
    return p;
  }

  static ScratchDir* dir_;
  static std::string survey_, sparse_, dense_, first_log_;
  ScratchDir scratch_;
};
ScratchDir* MvsCli::dir_ = nullptr;
std::string MvsCli::survey_, MvsCli::sparse_, MvsCli::dense_, MvsCli::first_log_;

TEST_F(MvsCli, DepthMapsMatchTheTrueDepths) {
  EXPECT_NE(first_log_.find("8 depth maps, 8 computed, 0 reused"), std::string::npos) << first_log_;
  const DenseInput input = ReadDenseInput(Project::Open(dense_));
  std::size_t truth = 0, estimated = 0, within = 0, maps = 0;
  double worst_median = 0;
  for (const DenseView& v : input.views) {
    if (!v.left) continue;
    const DepthMap map = ReadDepthMap(dense_ + "/dense/depth/" + v.name + ".depth");
    EXPECT_EQ(map.image_name, v.name);
    EXPECT_TRUE(map.HasNormals());
    EXPECT_TRUE(map.HasConfidence());
    const std::string frame = fs::path(v.name).stem().string();
    const DepthAccuracy a = CompareWithTrueDepth(map, v.camera,
                                                 ReadDepthImage(survey_ + "/gt/depth/" + frame + ".tif"),
                                                 v.source_camera);
    truth += a.true_pixels;
    estimated += a.estimated;
    worst_median = std::max(worst_median, a.median_relative);
    within += static_cast<std::size_t>(a.within_1_percent * a.estimated);
    std::printf("stereo %s: completeness %.3f, median %.4f %%, within 1 %% %.3f\n", v.name.c_str(),
                a.completeness, 100 * a.median_relative, a.within_1_percent);
    EXPECT_GT(a.within_1_percent, 0.5) << v.name;
    ++maps;
  }
  EXPECT_EQ(maps, 8u);
  std::printf("stereo, all maps: completeness %.3f, within 1 %% %.3f\n",
              static_cast<double>(estimated) / truth, static_cast<double>(within) / estimated);
  // Quarter size (f = 350 px, disparities near 55 px at 1.6 m, so 1 % of the depth is half a
  // pixel): measured (the lines printed above) a median error of 0.12 to 0.42 % of the depth
  // per map, 65 to 97 % of each map within 1 % (the end frames, over the nearly plain tank
  // floor, are the worst), 89 % of all, completeness 0.58 (a strip of each left image is outside
  // the right one's view). The full-size figures are in benchmarks/mvs/RESULTS.md.
  EXPECT_LT(worst_median, 0.006);
  EXPECT_GT(static_cast<double>(within) / estimated, 0.8);
  EXPECT_GT(static_cast<double>(estimated) / truth, 0.5);
  // The COLMAP export holds the same depths.
  const DenseView& first = input.views.front();
  const DepthMap ours = ReadDepthMap(dense_ + "/dense/depth/" + first.name + ".depth");
  const DepthMap theirs =
      ReadColmapDepthMap(dense_ + "/dense/stereo/depth_maps/" + first.name + ".geometric.bin");
  ASSERT_EQ(theirs.depth.size(), ours.depth.size());
  for (std::size_t k = 0; k < ours.depth.size(); k += 97) {
    if (std::isfinite(ours.depth[k])) {
      EXPECT_FLOAT_EQ(theirs.depth[k], ours.depth[k]);
    }
  }
}

TEST_F(MvsCli, FusedCloudLiesOnTheTrueSurface) {
  PointCloud cloud = ReadPointCloud(dense_ + "/dense/fused.ply");
  ReadVisibility(dense_ + "/dense/fused.ply.vis", cloud);
  ASSERT_GT(cloud.size(), 50000u);
  ASSERT_TRUE(cloud.HasNormals() && cloud.HasColours() && cloud.HasScales() && cloud.HasConfidences());
  for (std::size_t i = 0; i < cloud.size(); i += 101) {
    EXPECT_GE(cloud.Views(i).size(), 2u);
    // The footprint of a pixel at 1 to 3 m with f = 350 px.
    EXPECT_GT(cloud.scales[i], 1.0 / 350 * 0.9);
    EXPECT_LT(cloud.scales[i], 3.0 / 350);
    EXPECT_NEAR(cloud.normals[i].norm(), 1.0, 1e-4);
  }
  const std::string out = scratch_ / "eval";
  RunOk(Quote(Tool("benthic-eval")) + " --progress none --model " + Quote(dense_ + "/dense/fused.ply") +
        " --gt " + Quote(survey_ + "/gt/mesh.ply") + " --init poses --model-poses " +
        Quote(dense_ + "/dense/sparse/images.txt") + " --gt-visible --out " + Quote(out));
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  std::printf("fused: median %.4f m, mean %.4f m\n", m["model_to_gt"]["median"].get<double>(),
              m["model_to_gt"]["mean"].get<double>());
  // Measured: median 2.6 mm, mean 10.8 mm (a few far outliers over the plain floor), with
  // 4.6 mm pixels at 1.6 m.
  EXPECT_LT(m["model_to_gt"]["median"].get<double>(), 0.003) << m.dump(2);
  EXPECT_LT(m["model_to_gt"]["mean"].get<double>(), 0.015) << m.dump(2);
}

TEST_F(MvsCli, PatchMatchEngineMatchesTheTrueDepthsOfEveryImage) {
  const std::string p = Copy(sparse_, "p");
  const CommandResult r = RunCommand(Stage("benthic-mvs", p, "--engine patchmatch"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("patchmatch engine): 16 depth maps, 16 computed"), std::string::npos) << r.err;
  const DenseInput input = ReadDenseInput(Project::Open(p));
  std::size_t truth = 0, estimated = 0;
  double worst_median = 0;
  for (const DenseView& v : input.views) {
    if (!v.left) continue;  // the truth is the left images'
    const std::string frame = fs::path(v.name).stem().string();
    const DepthAccuracy a = CompareWithTrueDepth(
        ReadDepthMap(p + "/dense/depth/" + v.name + ".depth"), v.camera,
        ReadDepthImage(survey_ + "/gt/depth/" + frame + ".tif"), v.source_camera);
    truth += a.true_pixels;
    estimated += a.estimated;
    worst_median = std::max(worst_median, a.median_relative);
  }
  std::printf("patchmatch: completeness %.3f, worst median %.4f %%\n",
              static_cast<double>(estimated) / truth, 100 * worst_median);
  // Measured at quarter size: completeness 0.64, worst median error 0.32 % (after the
  // multi-view check; the plain tank floor is most of what is missing). The full-size figures are in benchmarks/mvs/RESULTS.md.
  EXPECT_GT(static_cast<double>(estimated) / truth, 0.6);
  EXPECT_LT(worst_median, 0.006);
  PointCloud cloud = ReadPointCloud(p + "/dense/fused.ply");
  EXPECT_GT(cloud.size(), 50000u);
}

TEST_F(MvsCli, ColmapFusesTheDepthMapsAndMeshesTheCloud) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  const std::string fused = scratch_ / "colmap-fused.ply";
  RunOk(Quote(Colmap()) + " stereo_fusion --workspace_path " + Quote(dense_ + "/dense") +
        " --workspace_format COLMAP --input_type geometric --StereoFusion.num_threads 2"
        " --output_path " + Quote(fused));
  EXPECT_GT(ReadPointCloud(fused).size(), 1000u);
  const std::string poisson = scratch_ / "poisson.ply";
  RunOk(Quote(Colmap()) + " poisson_mesher --input_path " + Quote(dense_ + "/dense/fused.ply") +
        " --PoissonMeshing.depth 6 --PoissonMeshing.trim 0 --PoissonMeshing.num_threads 2"
        " --output_path " + Quote(poisson));
  EXPECT_GT(fs::file_size(poisson), 10000u);
}

TEST_F(MvsCli, ColmapDelaunayMeshesTheWorkspace) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  const std::string delaunay = scratch_ / "delaunay.ply";
  const CommandResult r = RunCommand(Quote(Colmap()) + " delaunay_mesher --input_path " +
                                     Quote(dense_ + "/dense") + " --input_type dense "
                                     "--DelaunayMeshing.num_threads 2 --output_path " + Quote(delaunay));
  if (r.exit_code != 0 && (r.out + r.err).find("requires CGAL") != std::string::npos) {
    GTEST_SKIP() << "this colmap is built without CGAL (Debian's is): delaunay_mesher cannot run";
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(delaunay), 10000u);
}

TEST_F(MvsCli, RerunReusesTheMapsAndForceRedoesThem) {
  const std::string p = Copy(sparse_, "p");  // a copy's files are new: its first run computes
  ASSERT_EQ(RunCommand(Stage("benthic-mvs", p)).exit_code, 0);
  const std::string first = ReadTextFile(p + "/dense/fused.ply");
  CommandResult r = RunCommand(Stage("benthic-mvs", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("8 depth maps, 0 computed, 8 reused"), std::string::npos) << r.err;
  EXPECT_TRUE(ReadTextFile(p + "/dense/fused.ply") == first);
  // Another option redoes them, and so does --force.
  r = RunCommand(Stage("benthic-mvs", p, "--block-size 7"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("8 computed, 0 reused"), std::string::npos) << r.err;
  r = RunCommand(Stage("benthic-mvs", p, "--block-size 7 --force"));
  EXPECT_NE(r.err.find("8 computed, 0 reused"), std::string::npos) << r.err;
}

TEST_F(MvsCli, ImageRangesTogetherGiveTheWholeRun) {
  const std::string p = Copy(sparse_, "p");
  CommandResult r = RunCommand(Stage("benthic-mvs", p, "--image-range 0:5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("not fused yet"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p + "/dense/fused.ply"));
  r = RunCommand(Stage("benthic-mvs", p, "--image-range 5:8"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("8 depth maps, 3 computed"), std::string::npos) << r.err;
  EXPECT_TRUE(ReadTextFile(p + "/dense/fused.ply") == ReadTextFile(dense_ + "/dense/fused.ply"));
}

TEST_F(MvsCli, KilledRunResumesToTheSameCloud) {
  const std::string p = Copy(sparse_, "p");
  RunAndKill({Tool("benthic-mvs"), "--progress", "none", "--project", p}, std::chrono::seconds(2));
  const CommandResult r = RunCommand(Stage("benthic-mvs", p));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(ReadTextFile(p + "/dense/fused.ply") == ReadTextFile(dense_ + "/dense/fused.ply"));
}

TEST_F(MvsCli, BadInputIsRefusedAndNothingIsLost) {
  const std::string p = Copy(dense_, "p");
  const std::string before = ReadTextFile(p + "/dense/fused.ply");
  struct Case {
    std::string options, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--image-range 5:2", "--image-range 5:2: expected FIRST:END"},
           {"--image-range 0:9", "--image-range 0:9"},
           {"--image-range x", "--image-range x"},
           {"--depth-tolerance nan", "depth-tolerance"},
           {"--neighbours 0", "neighbours"},
           {"--neighbours 33", "neighbours"},
           {"--block-size 6", "--block-size 6: must be odd"},
           {"--sgbm-p1 40 --sgbm-p2 32", "--sgbm-p2 must be more than --sgbm-p1"}}) {
    const CommandResult r = RunCommand(Stage("benthic-mvs", p, c.options + " --force"));
    EXPECT_EQ(r.exit_code, 2) << c.options << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.options << "\n" << r.err;
  }
  EXPECT_TRUE(ReadTextFile(p + "/dense/fused.ply") == before);
  // A workspace image replaced behind benthic's back: fusion names it. (The copy's first run
  // redoes its maps: a copy's files are new.)
  ASSERT_EQ(RunCommand(Stage("benthic-mvs", p)).exit_code, 0);
  const std::string fused_before_replacing = ReadTextFile(p + "/dense/fused.ply");
  const std::string workspace_image = p + "/dense/images/left/0000.png";
  WriteTestImage(workspace_image, 100, 80);
  CommandResult replaced = RunCommand(Stage("benthic-mvs", p));
  EXPECT_EQ(replaced.exit_code, 2) << replaced.err;
  EXPECT_NE(replaced.err.find(workspace_image + ": 100 x 80 pixels"), std::string::npos)
      << replaced.err;
  EXPECT_TRUE(ReadTextFile(p + "/dense/fused.ply") == fused_before_replacing);
  // No model.
  const std::string q = Copy(sparse_, "q");
  fs::remove_all(q + "/sparse");
  CommandResult r = RunCommand(Stage("benthic-mvs", q));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no sparse model"), std::string::npos) << r.err;
  // An image replaced by one of another size, and a missing one: named.
  const Project project = Project::Open(p);
  const std::string colour = project.VariantPaths("colour").begin()->second;
  const std::string fused = ReadTextFile(p + "/dense/fused.ply");
  WriteTestImage(colour, 100, 80);
  r = RunCommand(Stage("benthic-mvs", p, "--force"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(colour + ": the image is 100 x 80 pixels"), std::string::npos) << r.err;
  fs::remove(colour);
  r = RunCommand(Stage("benthic-mvs", p, "--force"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(colour), std::string::npos) << r.err;
  EXPECT_TRUE(ReadTextFile(p + "/dense/fused.ply") == fused);
}

}  // namespace
}  // namespace benthic
