// The report's page on a small project made here: every section present, saying "not
// available" while its input is missing and showing it once there; bad input.
#include "benthic/report/report.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "benthic/camera/camera.h"
#include "benthic/core/project.h"
#include "benthic/geometry/ply.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/image/image_io.h"
#include "benthic/model/colmap_model.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using namespace benthic::testing;

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (part) << "'"

// The body of section `id` (from its tag to the next section's).
std::string SectionOf(const std::string& page, const std::string& id) {
  const std::size_t start = page.find("<section id=\"" + id + "\">");
  if (start == std::string::npos) return "";
  return page.substr(start, page.find("</section>", start) - start);
}

// A mono project of three frames (images/img_0.png ...), the first with a colour-corrected copy.
class ReportProject : public ::testing::Test {
 protected:
  void SetUp() override {
    PendingDatabase pending(dir_.Path());
    Database& db = pending.Db();
    db.SetMeta("image_root", dir_ / "images");
    db.SetMeta("mode", "mono");
    camera_ = CameraFromOpenCv((Eigen::Matrix3d() << 50, 0, 31.5, 0, 50, 23.5, 0, 0, 1).finished(),
                               {0.01, -0.002, 0, 0}, 64, 48);
    camera_.camera_id = db.AddCamera(ToCameraRow(camera_));
    for (int i = 0; i < 3; ++i) {
      const std::string name = "img_" + std::to_string(i) + ".png";
      WriteTestImage(dir_ / ("images/" + name), 64, 48, i);
      images_.push_back(db.AddImage({ImageId(), name, camera_.camera_id}));
      db.AddFrame({FrameId(), std::to_string(i), {}, RigId(), images_.back(), ImageId()});
    }
    WriteTestImage(dir_ / "images/colour/img_0.png", 64, 48, 9);
    db.SetImageVariant({images_[0], "colour", "images/colour/img_0.png", StageRunId(1)});
    pending.Commit();
  }

  std::string Report() {
    const std::string page = WriteReport(dir_.Path(), ReportOptions{}, NoProgress());
    EXPECT_EQ(page, fs::absolute(dir_ / "report/index.html").lexically_normal().string());
    return ReadTextFile(page);
  }

  // Images 1 and 3 registered at x = 0 and x = 2 (looking along +z), two points seen by both.
  void WriteSparseModel() {
    Reconstruction model;
    model.cameras[camera_.camera_id] = camera_;
    for (const int i : {0, 2}) {
      ModelImage image{images_[i], camera_.camera_id, "img_" + std::to_string(i) + ".png",
                       Rigid3d({1, 0, 0, 0}, {-2.0 * (i / 2), 0, 0}), {{10, 10}, {20, 20}},
                       {Point3DId(1), Point3DId(2)}};
      model.images[images_[i]] = image;
    }
    model.points[Point3DId(1)] = {{0, 0, 5}, {200, 0, 0}, 0.3, {{images_[0], 0}, {images_[2], 0}}};
    model.points[Point3DId(2)] = {{1, 1, 5}, {0, 200, 0}, 0.7, {{images_[0], 1}, {images_[2], 1}}};
    WriteColmapTextModel(dir_ / "sparse", model);
  }

  ScratchDir dir_;
  Camera camera_;
  std::vector<ImageId> images_;
};

TEST_F(ReportProject, EverySectionSaysWhatIsNotThereYet) {
  const std::string page = Report();
  for (const std::string& id : ReportSectionIds()) {
    EXPECT_NE(page.find("<section id=\"" + id + "\">"), std::string::npos) << id;
  }
  EXPECT_EQ(ReportSectionIds().size(), 9u);
  EXPECT_CONTAINS(SectionOf(page, "survey"), "frames: 3, images: 3");
  EXPECT_CONTAINS(SectionOf(page, "survey"), "<td>OPENCV</td><td>64 x 48</td><td>50, 50</td>");
  EXPECT_CONTAINS(SectionOf(page, "survey"), "k1 0.01, k2 -0.002, p1 0, p2 0");
  EXPECT_CONTAINS(SectionOf(page, "survey"), "water: not recorded");
  EXPECT_CONTAINS(SectionOf(page, "stages"), "not available: no stage has run in this project");
  for (const char* id : {"trajectory", "reprojection"}) {
    EXPECT_CONTAINS(SectionOf(page, id), "not available: there is no sparse model yet");
  }
  EXPECT_CONTAINS(SectionOf(page, "coverage"), "not available: no dense cloud");
  EXPECT_CONTAINS(SectionOf(page, "mesh-view"), "not available: there is no mesh yet");
  EXPECT_CONTAINS(SectionOf(page, "ground-truth"), "not available: no evaluation");
  // Thumbnails of the first, middle and last frames; only the first has a corrected copy.
  const std::string thumbs = SectionOf(page, "thumbnails");
  for (const char* file : {"frame-0-original.png", "frame-0-colour.png", "frame-1-original.png",
                           "frame-2-original.png"}) {
    EXPECT_CONTAINS(thumbs, std::string("src=\"thumbs/") + file + "\"");
    EXPECT_TRUE(fs::is_regular_file(dir_ / (std::string("report/thumbs/") + file))) << file;
  }
  EXPECT_FALSE(fs::exists(dir_ / "report/thumbs/frame-1-colour.png"));
  EXPECT_CONTAINS(thumbs, "not available: no colour-corrected copy");
}

TEST_F(ReportProject, ShowsTheModelTheProductsAndTheEvaluation) {
  WriteSparseModel();
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 5}, {2, 0, 5}, {2, 1, 5}, {0, 1, 5}};
  mesh.faces = {{0, 1, 2}, {0, 2, 3}};
  fs::create_directories(dir_ / "mesh");
  WriteMeshPly(dir_ / "mesh/mesh.ply", mesh);
  fs::create_directories(dir_ / "eval");
  WriteTextFile(dir_ / "eval/metrics.json",
                R"({"model": {"path": "m.ply", "kind": "mesh"}, "gt": {"path": "gt.ply"}})");
  WriteTextFile(dir_ / "eval/table.md", "| System | Mean [m] |\n|---|---:|\n| p | 0.0108 |\n");
  WriteTextFile(dir_ / "eval/histogram.svg", "<svg id=\"eval-svg\"></svg>\n");
  const std::uint8_t pixel[3] = {1, 2, 3};
  WriteImage8(dir_ / "eval/heatmap.png", pixel, 1, 1, 3);

  const std::string page = Report();
  const std::string trajectory = SectionOf(page, "trajectory");
  EXPECT_CONTAINS(trajectory, "<svg");
  EXPECT_EQ(trajectory.find("class=\"unregistered\""), trajectory.rfind("class=\"unregistered\""));
  EXPECT_CONTAINS(trajectory, "<title>img_1.png (unregistered)</title>");
  EXPECT_CONTAINS(trajectory, "unregistered frames: 1 (img_1.png)");
  const std::string histogram = SectionOf(page, "reprojection");
  EXPECT_CONTAINS(histogram, "<svg");
  EXPECT_CONTAINS(histogram, "n = 2, mean 0.5 (dashed)");
  EXPECT_CONTAINS(SectionOf(page, "coverage"), "src=\"coverage.png\"");
  EXPECT_CONTAINS(SectionOf(page, "coverage"), "the sparse points (sparse/points3D.txt, 2 points");
  EXPECT_TRUE(fs::is_regular_file(dir_ / "report/coverage.png"));
  EXPECT_CONTAINS(SectionOf(page, "products"), "4 vertices, 2 faces");
  EXPECT_CONTAINS(SectionOf(page, "mesh-view"), "src=\"mesh-view.png\"");
  EXPECT_CONTAINS(SectionOf(page, "mesh-view"), "coloured by depth");
  EXPECT_TRUE(fs::is_regular_file(dir_ / "report/mesh-view.png"));
  const std::string gt = SectionOf(page, "ground-truth");
  EXPECT_CONTAINS(gt, "<td>p</td><td>0.0108</td>");
  EXPECT_CONTAINS(gt, "<svg id=\"eval-svg\">");
  EXPECT_CONTAINS(gt, "src=\"eval-heatmap.png\"");
  EXPECT_EQ(ReadTextFile(dir_ / "report/eval-heatmap.png"), ReadTextFile(dir_ / "eval/heatmap.png"));
}

TEST_F(ReportProject, AnUnreadableInputIsNamedInItsSection) {
  WriteTextFile(dir_ / "dense/fused.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 9\n"
                                          "property float x\nend_header\n");
  const std::string page = Report();
  EXPECT_CONTAINS(SectionOf(page, "coverage"), "not available: " + (dir_ / "dense/fused.ply"));
  // The products' figures come from the header alone, which is whole.
  EXPECT_CONTAINS(SectionOf(page, "products"), "9 vertices; vertex properties: x");
}

TEST(WriteReport, RefusesAFolderThatIsNotAProject) {
  ScratchDir dir;
  const std::string message =
      BadInputMessage([&] { WriteReport(dir.Path(), ReportOptions{}, NoProgress()); });
  EXPECT_CONTAINS(message, dir.Path());
  EXPECT_FALSE(fs::exists(dir / "report"));
}

}  // namespace
}  // namespace benthic
