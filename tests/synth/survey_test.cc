// A whole synthetic survey, checked through its files against exact answers: the ground-truth
// mesh and the images agree with OpenCV's camera model, the depth maps with the mesh, stereo
// triangulation recovers surface points, and the same seed gives the same bytes.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "benthic/camera/calibration.h"
#include "benthic/camera/flat_port.h"
#include "benthic/core/error.h"
#include "benthic/model/poses_file.h"
#include "benthic/synth/renderer.h"
#include "benthic/synth/rig_preset.h"
#include "benthic/synth/synth.h"
#include "testing/testing.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

using testing::ReadTextFile;
using testing::ScratchDir;

using PlyMesh = OpenMesh::TriMesh_ArrayKernelT<>;

void Generate(const std::string& out, const std::string& scene, const std::string& rig,
              int seed = 7, int frames = 3, double scale = 0.2, const std::string& port = "none") {
  SynthOptions o;
  o.port = port;
  o.scene = scene;
  o.rig = rig;
  o.out = out;
  o.seed = seed;
  o.frames = frames;
  o.scale = scale;
  o.Check();
  CommonOptions common;
  common.uses_project = false;
  ToolContext context{common, NoProgress(), RunInfo{"synth", "", "{}"}};
  GenerateSurvey(o, context);
}

// A survey shared by the tests of this file (rendering once keeps the suite quick).
class Survey : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    Generate(*dir_ / "tank", "tank", "highend");
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string Path(const std::string& name) { return *dir_ / ("tank/" + name); }
  static ScratchDir* dir_;
};
ScratchDir* Survey::dir_ = nullptr;

cv::Mat CameraMatrix(const Camera& c) {
  const Eigen::Matrix3d K = OpenCvCameraMatrix(c);
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m.at<double>(r, k) = K(r, k);
  return m;
}

// OpenCV's projection of world points into a camera at cam_from_world, in COLMAP's pixels.
std::vector<Eigen::Vector2d> ProjectWithOpenCv(const Camera& camera, const Rigid3d& cam_from_world,
                                               const std::vector<Eigen::Vector3d>& world) {
  std::vector<cv::Point3d> object;
  for (const auto& p : world) object.emplace_back(p.x(), p.y(), p.z());
  const Eigen::Matrix3d R = cam_from_world.rotation.toRotationMatrix();
  cv::Mat rmat(3, 3, CV_64F), rvec, tvec(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) rmat.at<double>(r, k) = R(r, k);
    tvec.at<double>(r) = cam_from_world.translation[r];
  }
  cv::Rodrigues(rmat, rvec);
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, rvec, tvec, CameraMatrix(camera), OpenCvDistortion(camera), image);
  std::vector<Eigen::Vector2d> out;
  for (const auto& q : image) out.push_back(ColmapFromOpenCvPixel({q.x, q.y}));
  return out;
}

TEST_F(Survey, WritesEveryFile) {
  for (const char* f : {"left/0000.png", "right/0002.png", "calibration.yaml", "scene.yaml",
                        "gt/true_calibration.yaml", "gt/mesh.ply", "gt/poses.txt",
                        "gt/depth/0001.tif", "gt/albedo/0002.png"}) {
    EXPECT_TRUE(fs::exists(Path(f))) << f;
  }
  const cv::Mat left = cv::imread(Path("left/0000.png"), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(left.cols, 272);  // 1360 x 0.2
  EXPECT_EQ(left.rows, 205);  // 1024 x 0.2, rounded
  EXPECT_EQ(left.type(), CV_8UC3);
  const std::string scene = ReadTextFile(Path("scene.yaml"));
  EXPECT_EQ(scene.rfind("format: benthic-synth-scene\nversion: 1\n", 0), 0u) << scene;
  EXPECT_NE(scene.find("seed: 7"), std::string::npos);
  EXPECT_EQ(ReadTextFile(Path("gt/poses.txt")).rfind("# benthic-synth poses 1\n", 0), 0u);
  EXPECT_EQ(ReadTextFile(Path("gt/mesh.ply")).rfind("ply\nformat binary_little_endian 1.0", 0),
            0u);
}

TEST_F(Survey, MeshPointsProjectWhereTheRenderersRaysHitThem) {
  const StereoRig truth = ReadStereoCalibration({Path("gt/true_calibration.yaml")}, "m");
  const std::vector<Rigid3d> poses = ReadSynthPoses(Path("gt/poses.txt"));
  ASSERT_EQ(poses.size(), 3u);
  PlyMesh ply;
  ply.request_vertex_colors();
  OpenMesh::IO::Options read_options = OpenMesh::IO::Options::VertexColor;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(ply, Path("gt/mesh.ply"), read_options));
  // Rebuild the scene the renderer saw from the files alone.
  TriangleMesh mesh;
  for (const auto& v : ply.vertices()) {
    const auto p = ply.point(v);
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
    mesh.normals.emplace_back(0, 0, 1);
  }
  for (const auto& f : ply.faces()) {
    Eigen::Vector3i t;
    int k = 0;
    for (const auto& v : ply.fv_range(f)) t[k++] = v.idx();
    mesh.faces.push_back(t);
  }
  const AlbedoMap albedo(0, 0, 1, 2, 2);
  const Renderer renderer(mesh, albedo);

  const Rigid3d& cam_from_world = poses[1];
  const Eigen::Vector3d centre = cam_from_world.Inverse().translation;
  // Points of the ground-truth mesh inside its triangles. (A ray aimed exactly at a vertex can
  // slip between the triangles that share it in Embree's single-precision test, so the exact
  // vertices themselves are not used.)
  std::vector<Eigen::Vector3d> vertices;
  for (std::size_t i = 0; i < mesh.faces.size(); i += 197) {
    const Eigen::Vector3i& t = mesh.faces[i];
    vertices.push_back(0.3 * mesh.vertices[t[0]].cast<double>() +
                       0.3 * mesh.vertices[t[1]].cast<double>() +
                       0.4 * mesh.vertices[t[2]].cast<double>());
  }
  const auto pixels = ProjectWithOpenCv(truth.left, cam_from_world, vertices);
  int checked = 0;
  double worst = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& p = pixels[i];
    const Eigen::Vector3d in_camera = cam_from_world * vertices[i];
    if (in_camera.z() <= 0 || p.x() < 1 || p.y() < 1 || p.x() > truth.left.width - 1 ||
        p.y() > truth.left.height - 1) {
      continue;
    }
    const Eigen::Vector3d ray = CameraRayFromImage(truth.left, p);
    const auto hit = renderer.Cast(centre, (cam_from_world.rotation.inverse() * ray).normalized());
    ASSERT_TRUE(hit.has_value()) << vertices[i].transpose() << " at " << p.transpose();
    if ((hit->point - vertices[i]).norm() > 1e-3) continue;  // hidden behind a nearer surface
    const Eigen::Vector2d back = ProjectWithOpenCv(truth.left, cam_from_world, {hit->point})[0];
    worst = std::max(worst, (back - p).norm());
    ++checked;
  }
  EXPECT_GT(checked, 200);
  EXPECT_LT(worst, 0.05) << "pixels";
}

TEST_F(Survey, DepthMapsAreTheRayHitDistanceAlongTheAxis) {
  const StereoRig truth = ReadStereoCalibration({Path("gt/true_calibration.yaml")}, "m");
  const std::vector<Rigid3d> poses = ReadSynthPoses(Path("gt/poses.txt"));
  const cv::Mat depth = cv::imread(Path("gt/depth/0001.tif"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_32FC1);
  ASSERT_EQ(depth.cols, truth.left.width);
  // Each centre ray scaled to its depth is a surface point; OpenCV projects it back onto the
  // pixel centre.
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> centres;
  const Rigid3d world_from_cam = poses[1].Inverse();
  for (int y = 3; y < depth.rows; y += 17) {
    for (int x = 5; x < depth.cols; x += 19) {
      const float z = depth.at<float>(y, x);
      ASSERT_TRUE(std::isfinite(z) && z > 1.2 && z < 1.7) << x << "," << y << ": " << z;
      const Eigen::Vector2d c(x + 0.5, y + 0.5);
      points.push_back(world_from_cam * (z * CameraRayFromImage(truth.left, c)));
      centres.push_back(c);
    }
  }
  const auto back = ProjectWithOpenCv(truth.left, poses[1], points);
  for (std::size_t i = 0; i < back.size(); ++i) {
    ASSERT_LT((back[i] - centres[i]).norm(), 1e-3) << i;
    // On the survey's surfaces: the floor at 0, the board at 2 cm, rocks up to 0.35 m.
    ASSERT_GT(points[i].z(), -0.005);
    ASSERT_LT(points[i].z(), 0.4);
  }
}

TEST_F(Survey, StereoTriangulationRecoversSurfacePoints) {
  const StereoRig truth = ReadStereoCalibration({Path("gt/true_calibration.yaml")}, "m");
  const std::vector<Rigid3d> poses = ReadSynthPoses(Path("gt/poses.txt"));
  const Rigid3d left_from_world = poses[1];
  const Rigid3d right_from_world = truth.right_from_left * left_from_world;
  const cv::Mat depth = cv::imread(Path("gt/depth/0001.tif"), cv::IMREAD_UNCHANGED);
  // Surface points seen by the left camera.
  std::vector<Eigen::Vector3d> points;
  for (int y = 20; y < depth.rows - 20; y += 23) {
    for (int x = 20; x < depth.cols / 2; x += 23) {
      const Eigen::Vector2d c(x + 0.5, y + 0.5);
      points.push_back(left_from_world.Inverse() *
                       (depth.at<float>(y, x) * CameraRayFromImage(truth.left, c)));
    }
  }
  const auto in_left = ProjectWithOpenCv(truth.left, left_from_world, points);
  const auto in_right = ProjectWithOpenCv(truth.right, right_from_world, points);
  const auto normalised = [](const Camera& cam, const std::vector<Eigen::Vector2d>& px) {
    std::vector<cv::Point2d> in, out;
    for (const auto& p : px) {
      const Eigen::Vector2d q = OpenCvFromColmapPixel(p);
      in.emplace_back(q.x(), q.y());
    }
    cv::undistortPoints(in, out, CameraMatrix(cam), OpenCvDistortion(cam), cv::noArray(),
                        cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100,
                                         1e-15));
    return out;
  };
  const auto projection = [](const Rigid3d& cam_from_world) {
    cv::Mat P(3, 4, CV_64F);
    const Eigen::Matrix3d R = cam_from_world.rotation.toRotationMatrix();
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) P.at<double>(r, k) = R(r, k);
      P.at<double>(r, 3) = cam_from_world.translation[r];
    }
    return P;
  };
  cv::Mat homogeneous;
  cv::triangulatePoints(projection(left_from_world), projection(right_from_world),
                        normalised(truth.left, in_left), normalised(truth.right, in_right),
                        homogeneous);
  homogeneous.convertTo(homogeneous, CV_64F);
  ASSERT_GT(points.size(), 20u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double w = homogeneous.at<double>(3, i);
    const Eigen::Vector3d p(homogeneous.at<double>(0, i) / w, homogeneous.at<double>(1, i) / w,
                            homogeneous.at<double>(2, i) / w);
    const double range = (p - left_from_world.Inverse().translation).norm();
    EXPECT_LT((p - points[i]).norm() / range, 1e-6) << i;
  }
}

TEST_F(Survey, ImagesLookUnderwater) {
  const cv::Mat image = cv::imread(Path("left/0001.png"));  // BGR
  const cv::Scalar mean = cv::mean(image);
  // Red is lost first: a blue-green cast.
  EXPECT_LT(mean[2], 0.8 * mean[1]) << "red " << mean[2] << " green " << mean[1];
  EXPECT_LT(mean[2], 0.8 * mean[0]) << "red " << mean[2] << " blue " << mean[0];
  // Lit centre, darker corners.
  const int w = image.cols, h = image.rows;
  const double centre = cv::mean(image(cv::Rect(w / 2 - 10, h / 2 - 10, 20, 20)))[1];
  const double corner = cv::mean(image(cv::Rect(0, 0, 20, 20)))[1];
  EXPECT_GT(centre, 1.3 * corner);
  // The albedo ground truth has no cast.
  const cv::Scalar albedo = cv::mean(cv::imread(Path("gt/albedo/0001.png")));
  EXPECT_GT(albedo[2], 0.9 * albedo[0]);
}

TEST(SurveyGeneration, SameSeedSameBytesOtherSeedOtherImages) {
  ScratchDir dir;
  Generate(dir / "a", "plane", "lowcost", 3, 2, 0.15);
  Generate(dir / "b", "plane", "lowcost", 3, 2, 0.15);
  Generate(dir / "c", "plane", "lowcost", 4, 2, 0.15);
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "a")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir / "a");
    EXPECT_EQ(ReadTextFile(entry.path()), ReadTextFile(dir / ("b/" + relative.string())))
        << relative;
    ++files;
  }
  EXPECT_EQ(files, 2 * 2 + 2 * 2 + 5);
  EXPECT_TRUE(fs::exists(dir / "a/left/0001.jpg"));  // the low-cost rig writes JPEG
  EXPECT_NE(ReadTextFile(dir / "a/left/0000.jpg"), ReadTextFile(dir / "c/left/0000.jpg"));
}

TEST(SurveyGeneration, LowCostCalibrationIsOffByCalibrationSizedErrors) {
  ScratchDir dir;
  Generate(dir / "lc", "transect", "lowcost", 7, 2, 0.1);
  const StereoRig given = ReadStereoCalibration({dir / "lc/calibration.yaml"}, "m");
  const StereoRig truth = ReadStereoCalibration({dir / "lc/gt/true_calibration.yaml"}, "m");
  EXPECT_NEAR(given.left.Fx() / truth.left.Fx(), 1.005, 1e-9);
  EXPECT_NEAR(given.BaselineM() / truth.BaselineM(), 1.01, 1e-9);
  EXPECT_NEAR(truth.BaselineM(), 0.15, 0.001);
  const double angle =
      given.right_from_left.rotation.angularDistance(truth.right_from_left.rotation);
  EXPECT_NEAR(angle * 180 / 3.14159265358979, 0.1, 1e-6);
  EXPECT_LT(truth.left.params[4], -0.2);  // strong radial distortion
}

TEST(SurveyGeneration, FlatPortBendsTheRaysByTheTrueGeometry) {
  ScratchDir dir;
  Generate(dir / "port", "plane", "highend", 7, 2, 0.15, "flat");
  ASSERT_TRUE(fs::exists(dir / "port/gt/port.yaml"));
  const StereoRig truth = ReadStereoCalibration({dir / "port/gt/true_calibration.yaml"}, "m");
  const StereoRig given = ReadStereoCalibration({dir / "port/calibration.yaml"}, "m");
  const FlatPort port;  // the defaults benthic-synth uses, as gt/port.yaml states
  EXPECT_NE(ReadTextFile(dir / "port/gt/port.yaml").find("n_water: 1.34"), std::string::npos);
  EXPECT_NEAR(truth.left.Fx() * port.n_water, given.left.Fx(), 1e-9);  // in air vs in water
  const std::vector<Rigid3d> poses = ReadSynthPoses(dir / "port/gt/poses.txt");
  const cv::Mat depth = cv::imread(dir / "port/gt/depth/0000.tif", cv::IMREAD_UNCHANGED);
  const Rigid3d world_from_cam = poses[0].Inverse();
  int checked = 0;
  double pinhole_worst = 0;
  for (int y = 0; y < depth.rows; y += 7) {
    for (int x = 0; x < depth.cols; x += 7) {
      const float z = depth.at<float>(y, x);
      if (!std::isfinite(z)) continue;  // off the board: water only
      // The refracted ray from the window, followed to the depth along the axis, must land on
      // the board (world z = 0).
      const PortRay ray = RefractThroughFlatPort(port, CameraRayFromImage(truth.left, {x + 0.5, y + 0.5}));
      const Eigen::Vector3d in_camera =
          ray.origin + ray.direction * ((z - ray.origin.z()) / ray.direction.z());
      ASSERT_NEAR((world_from_cam * in_camera).z(), 0.0, 1e-5) << x << "," << y;
      // The in-water pinhole handed to the pipeline only approximates this.
      const Eigen::Vector2d pinhole = ImageFromCamera(given.left, in_camera);
      pinhole_worst = std::max(pinhole_worst, (pinhole - Eigen::Vector2d(x + 0.5, y + 0.5)).norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // Refraction is not a pinhole camera: tan(angle in air) / tan(angle in water) grows away
  // from the axis (paraxially it is n_water), so the corners move by several percent of the
  // focal length.
  EXPECT_GT(pinhole_worst, 0.05);
  EXPECT_LT(pinhole_worst, 0.1 * given.left.Fx());
}

TEST(SurveyGeneration, RefusesAnExistingFolderWithoutForce) {
  ScratchDir dir;
  fs::create_directories(dir / "taken");
  testing::WriteTextFile(dir / "taken/keep.txt", "mine");
  EXPECT_THROW(Generate(dir / "taken", "plane", "highend", 7, 2, 0.1), BadInput);
  EXPECT_EQ(ReadTextFile(dir / "taken/keep.txt"), "mine");
}

// Surveys larger than the presets' full size (for the stereo filters' size scaling): --scale 2
// doubles the images and the intrinsics, up to 4.
TEST(RigPreset, ScalesAboveFullSize) {
  const RigPreset p = MakeRigPreset("highend", 2);
  EXPECT_EQ(p.truth.left.width, 2720);
  EXPECT_EQ(p.truth.left.height, 2048);
  EXPECT_DOUBLE_EQ(p.truth.left.params[0], 2800);
  EXPECT_EQ(p.calibration.right.width, 2720);
  EXPECT_EQ(MakeRigPreset("lowcost", 4).truth.left.width, 2704);  // the action camera's own size
  EXPECT_NE(testing::BadInputMessage([] { MakeRigPreset("highend", 4.5); }).find("(0, 4]"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
