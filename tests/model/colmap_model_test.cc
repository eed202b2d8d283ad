// COLMAP's sparse model files and benthic's rig.txt: exact round trips (text and binary), the
// real colmap reading and converting what we write, camera model conversion, and bad input.
#include "benthic/model/colmap_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>

#include "benthic/model/rig_file.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

Rigid3d RandomPose(std::mt19937& rng, double scale) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return {q.normalized(), Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * scale};
}

// Two cameras (OPENCV left, FULL_OPENCV right) on one rig, three stereo frames and a mono
// image without 2D points; points with tracks over several images, 2D points without 3D.
Reconstruction MakeModel() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pixel(0.5, 1919.5);
  Reconstruction model;
  Camera left = CameraFromOpenCv(
      (Eigen::Matrix3d() << 1500.123456789, 0, 959.87654321, 0, 1501.9876543, 539.1234567, 0, 0, 1)
          .finished(),
      {-0.123456789, 0.0456, 1e-4, -2.5e-5}, 1920, 1080);
  left.camera_id = CameraId(3);
  Camera right = CameraFromOpenCv(
      (Eigen::Matrix3d() << 1498.5, 0, 961.1, 0, 1499.25, 540.9, 0, 0, 1).finished(),
      {-0.11, 0.04, 1e-4, 2e-5, 0.001, 0.3, -0.02, 0.005}, 1920, 1080);
  right.camera_id = CameraId(5);
  EXPECT_EQ(right.model, CameraModel::kFullOpenCv);
  model.cameras = {{left.camera_id, left}, {right.camera_id, right}};
  const ModelRig rig{RigId(2), left.camera_id, right.camera_id, RandomPose(rng, 0.06)};
  model.rigs[rig.rig_id] = rig;
  for (int f = 0; f < 3; ++f) {
    const ModelFrame frame{FrameId(10 + f), rig.rig_id, ImageId(2 * f + 1), ImageId(2 * f + 2),
                           RandomPose(rng, 3.0)};
    model.frames[frame.frame_id] = frame;
    for (const bool is_left : {true, false}) {
      ModelImage image;
      image.image_id = is_left ? frame.left_image_id : frame.right_image_id;
      image.camera_id = is_left ? left.camera_id : right.camera_id;
      image.name = std::string(is_left ? "left/" : "right/") + "img" + std::to_string(f) + ".png";
      image.cam_from_world =
          is_left ? frame.rig_from_world : rig.right_from_left * frame.rig_from_world;
      for (int i = 0; i < 6; ++i) image.points2d.emplace_back(pixel(rng), pixel(rng) / 2);
      image.point3d_ids.assign(6, Point3DId());
      model.images[image.image_id] = image;
    }
  }
  ModelImage mono{ImageId(7), left.camera_id, "mono/x.jpg", RandomPose(rng, 2.0), {}, {}};
  model.images[mono.image_id] = mono;
  // Point k (ids 100, 205, ...) is seen at 2D point k of the images with (id + k) % 3 != 0.
  for (int k = 0; k < 5; ++k) {
    const Point3DId id(100 + 105 * k);
    Point3D point;
    point.xyz = Eigen::Vector3d(0.1 * k + 1e-9, -0.7 / (k + 1), 3.3 + k / 7.0);
    point.rgb = {static_cast<std::uint8_t>(50 * k), 255, 0};
    point.error = 0.123456789 * (k + 1);
    for (std::int64_t image = 1; image <= 6; ++image) {
      if ((image + k) % 3 == 0) continue;
      point.track.push_back({ImageId(image), static_cast<std::uint32_t>(k)});
      model.images[ImageId(image)].point3d_ids[k] = id;
    }
    model.points[id] = point;
  }
  model.points[Point3DId(999)].xyz = {1, 2, 3};  // a point without a track
  return model;
}

void ExpectSamePose(const Rigid3d& a, const Rigid3d& b, double rotation_tolerance) {
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(a.rotation.coeffs()[i], b.rotation.coeffs()[i], rotation_tolerance);
  }
  EXPECT_EQ(a.translation, b.translation);
}

// Every field equal; doubles exactly, but rotations to `rotation_tolerance` (COLMAP normalises
// the quaternions it reads and writes, which may change their last bit).
void ExpectSameModel(const Reconstruction& a, const Reconstruction& b,
                     double rotation_tolerance = 0) {
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (const auto& [id, camera] : a.cameras) {
    const Camera& other = b.cameras.at(id);
    EXPECT_EQ(other.camera_id, camera.camera_id);
    EXPECT_EQ(other.model, camera.model);
    EXPECT_EQ(other.width, camera.width);
    EXPECT_EQ(other.height, camera.height);
    EXPECT_EQ(other.params, camera.params);
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (const auto& [id, image] : a.images) {
    const ModelImage& other = b.images.at(id);
    EXPECT_EQ(other.image_id, image.image_id);
    EXPECT_EQ(other.camera_id, image.camera_id);
    EXPECT_EQ(other.name, image.name);
    ExpectSamePose(other.cam_from_world, image.cam_from_world, rotation_tolerance);
    EXPECT_EQ(other.points2d, image.points2d);
    EXPECT_EQ(other.point3d_ids, image.point3d_ids);
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (const auto& [id, point] : a.points) {
    const Point3D& other = b.points.at(id);
    EXPECT_EQ(other.xyz, point.xyz);
    EXPECT_EQ(other.rgb, point.rgb);
    EXPECT_EQ(other.error, point.error);
    EXPECT_EQ(other.track, point.track);
  }
  ASSERT_EQ(a.rigs.size(), b.rigs.size());
  for (const auto& [id, rig] : a.rigs) {
    const ModelRig& other = b.rigs.at(id);
    EXPECT_EQ(other.rig_id, rig.rig_id);
    EXPECT_EQ(other.left_camera_id, rig.left_camera_id);
    EXPECT_EQ(other.right_camera_id, rig.right_camera_id);
    ExpectSamePose(other.right_from_left, rig.right_from_left, 0);
  }
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (const auto& [id, frame] : a.frames) {
    const ModelFrame& other = b.frames.at(id);
    EXPECT_EQ(other.frame_id, frame.frame_id);
    EXPECT_EQ(other.rig_id, frame.rig_id);
    EXPECT_EQ(other.left_image_id, frame.left_image_id);
    EXPECT_EQ(other.right_image_id, frame.right_image_id);
    ExpectSamePose(other.rig_from_world, frame.rig_from_world, 0);
  }
}

// The lines of a file, sorted, with images.txt's quaternions left out (colmap normalises them
// again, which may change their last digit; ExpectSameModel compares them as numbers).
std::vector<std::string> SortedLines(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(ReadTextFile(path));
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> fields;
    for (std::string word; words >> word;) fields.push_back(word);
    if (fields.size() == 10 && fields[0][0] != '#') {  // IMAGE_ID QW QX QY QZ TX TY TZ ...
      line = fields[0] + " q";
      for (std::size_t i = 5; i < 10; ++i) line += " " + fields[i];
    }
    lines.push_back(line);
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(ColmapModel, TextRoundTripIsExact) {
  ScratchDir dir;
  const Reconstruction model = MakeModel();
  WriteColmapTextModel(dir / "sparse/0", model);  // creates the folders
  EXPECT_EQ(FileNames(dir / "sparse/0"),
            (std::set<std::string>{"cameras.txt", "images.txt", "points3D.txt", "rig.txt"}));
  ExpectSameModel(ReadColmapModel(dir / "sparse/0"), model);
}

TEST(ColmapModel, BinaryRoundTripIsExact) {
  ScratchDir dir;
  const Reconstruction model = MakeModel();
  WriteColmapBinaryModel(dir.Path(), model);
  ExpectSameModel(ReadColmapModel(dir.Path()), model);
}

TEST(ColmapModel, TextFilesHaveColmapsHeaders) {
  ScratchDir dir;
  WriteColmapTextModel(dir.Path(), MakeModel());
  // 5 points seen in 4 of the 6 stereo images each: 20 observations over 7 images, 6 points.
  EXPECT_CONTAINS(ReadTextFile(dir / "cameras.txt"), "# Number of cameras: 2\n3 OPENCV 1920 1080 ");
  const std::string images = ReadTextFile(dir / "images.txt");
  EXPECT_CONTAINS(images,
                  "#   POINTS2D[] as (X, Y, POINT3D_ID)\n# Number of images: 7, mean "
                  "observations per image: 2.8571428571428572\n");
  EXPECT_CONTAINS(images, " 3 mono/x.jpg\n\n");  // an image without 2D points: an empty line
  EXPECT_CONTAINS(ReadTextFile(dir / "points3D.txt"),
                  "# Number of points: 6, mean track length: 3.3333333333333335\n");
  EXPECT_CONTAINS(ReadTextFile(dir / "points3D.txt"), "\n999 1 2 3 128 128 128 0 \n");
  EXPECT_CONTAINS(ReadTextFile(dir / "rig.txt"), "benthic-rig 1\n# RIG RIG_ID");
}

TEST(ColmapModel, ColmapReadsWhatWeWrite) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  ScratchDir dir;
  WriteColmapTextModel(dir / "text", MakeModel());
  const CommandResult analyzer =
      RunCommand(Quote(Colmap()) + " model_analyzer --path " + Quote(dir / "text"));
  ASSERT_EQ(analyzer.exit_code, 0) << analyzer.err;
  const std::string out = analyzer.out + analyzer.err;
  EXPECT_CONTAINS(out, "Cameras: 2\n");
  EXPECT_CONTAINS(out, "Registered images: 7\n");
  EXPECT_CONTAINS(out, "Points: 6\n");
  EXPECT_CONTAINS(out, "Observations: 20\n");
}

TEST(ColmapModel, ColmapConvertsWhatWeWrite) {
  if (Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
  ScratchDir dir;
  Reconstruction model = MakeModel();
  WriteColmapTextModel(dir / "text", model);
  for (const std::string type : {"BIN", "TXT"}) {
    std::filesystem::create_directories(dir / type);  // model_converter needs the folder
    const CommandResult converter =
        RunCommand(Quote(Colmap()) + " model_converter --input_path " + Quote(dir / "text") +
                   " --output_path " + Quote(dir / type) + " --output_type " + type);
    ASSERT_EQ(converter.exit_code, 0) << converter.err;
  }
  // colmap writes its records in hash order: compare the sets of lines, which are the same
  // byte for byte but for the quaternions.
  for (const char* file : {"cameras.txt", "images.txt", "points3D.txt"}) {
    EXPECT_EQ(SortedLines(dir / ("TXT/" + std::string(file))),
              SortedLines(dir / ("text/" + std::string(file))))
        << file;
  }
  model.rigs.clear();  // rig.txt is benthic's: colmap does not copy it
  model.frames.clear();
  ExpectSameModel(ReadColmapModel(dir / "BIN"), model, 1e-15);
  ExpectSameModel(ReadColmapModel(dir / "TXT"), model, 1e-15);
}

TEST(ColmapModel, TextIsPreferredOverBinary) {
  ScratchDir dir;
  Reconstruction model = MakeModel();
  WriteColmapBinaryModel(dir.Path(), model);
  model.points.erase(Point3DId(999));
  WriteColmapTextModel(dir.Path(), model);
  EXPECT_EQ(ReadColmapModel(dir.Path()).points.size(), model.points.size());
}

TEST(ColmapModel, MonoModelRemovesStaleRigFile) {
  ScratchDir dir;
  Reconstruction model = MakeModel();
  WriteColmapTextModel(dir.Path(), model);
  model.rigs.clear();
  model.frames.clear();
  WriteColmapTextModel(dir.Path(), model);
  EXPECT_FALSE(std::filesystem::exists(dir / "rig.txt"));
  EXPECT_TRUE(ReadColmapModel(dir.Path()).frames.empty());
}

TEST(ColmapModel, RadialModelsBecomeOpenCv) {
  ScratchDir dir;
  WriteTextFile(dir / "cameras.txt",
                "1 SIMPLE_RADIAL 640 480 500.5 320.25 240.75 -0.08\n"
                "2 RADIAL 640 480 480 321 239 -0.1 0.02\n"
                "3 SIMPLE_PINHOLE 640 480 510 320 240\n");
  WriteTextFile(dir / "images.txt", "");
  WriteTextFile(dir / "points3D.txt", "");
  const Reconstruction model = ReadColmapModel(dir.Path());
  const std::vector<std::vector<double>> expected_params = {
      {500.5, 500.5, 320.25, 240.75, -0.08, 0, 0, 0},
      {480, 480, 321, 239, -0.1, 0.02, 0, 0},
      {510, 510, 320, 240, 0, 0, 0, 0}};
  for (int id = 1; id <= 3; ++id) {
    const Camera& camera = model.cameras.at(CameraId(id));
    EXPECT_EQ(camera.model, CameraModel::kOpenCv);
    EXPECT_EQ(camera.params, expected_params[id - 1]);
    const double f = camera.params[0], cx = camera.params[2], cy = camera.params[3];
    const double k1 = camera.params[4], k2 = camera.params[5];
    for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.3, -0.2, 1.1), Eigen::Vector3d(-1, 0.5, 2),
                                     Eigen::Vector3d(0.01, 0.02, 5)}) {
      // COLMAP's SimpleRadial/RadialCameraModel::ImgFromCam.
      const double u = x.x() / x.z(), v = x.y() / x.z(), r2 = u * u + v * v;
      const double radial = k1 * r2 + k2 * r2 * r2;
      const Eigen::Vector2d colmap(f * (u + u * radial) + cx, f * (v + v * radial) + cy);
      EXPECT_LT((ImageFromCamera(camera, x) - colmap).norm(), 1e-9) << "camera " << id;
    }
  }
}

// A small valid text model; each bad-input case below replaces one of its files.
const std::string kCameras = "# cameras\n1 PINHOLE 640 480 500 500 320 240\n";
const std::string kImages =
    "# images\n1 1 0 0 0 0 0 0 1 a.png\n10 20 1 30 40 -1\n2 1 0 0 0 1 0 0 1 b.png\n"
    "11 21 1 31 41 -1\n";
const std::string kPoints = "# points\n1 0 0 5 255 0 0 0.5 1 0 2 0\n";

std::string ReadSmallModelWith(const std::string& file, const std::string& text) {
  ScratchDir dir;
  WriteTextFile(dir / "cameras.txt", file == "cameras.txt" ? text : kCameras);
  WriteTextFile(dir / "images.txt", file == "images.txt" ? text : kImages);
  WriteTextFile(dir / "points3D.txt", file == "points3D.txt" ? text : kPoints);
  const std::string message = BadInputMessage([&] { ReadColmapModel(dir.Path()); });
  EXPECT_CONTAINS(message, dir / file);
  return message;
}

TEST(ColmapModel, SmallModelIsValid) {
  ScratchDir dir;
  WriteTextFile(dir / "cameras.txt", kCameras);
  WriteTextFile(dir / "images.txt", kImages);
  WriteTextFile(dir / "points3D.txt", kPoints);
  const Reconstruction model = ReadColmapModel(dir.Path());
  EXPECT_EQ(model.images.at(ImageId(1)).point3d_ids[0], Point3DId(1));
  EXPECT_EQ(model.images.at(ImageId(2)).point3d_ids[0], Point3DId(1));
}

TEST(ColmapModel, BadCameras) {
  EXPECT_CONTAINS(ReadSmallModelWith("cameras.txt", "1 PINHOLE 640\n"), "line 1: expected");
  EXPECT_CONTAINS(ReadSmallModelWith("cameras.txt", "#\n1 PINHOLE 640 480 500 500 320\n"),
                  "line 2: camera 1 (PINHOLE) has 3 parameters, expected 4");
  const std::string fisheye =
      ReadSmallModelWith("cameras.txt", "1 OPENCV_FISHEYE 640 480 500 500 320 240 0 0 0 0\n");
  EXPECT_CONTAINS(fisheye, "line 1: camera 1 has model OPENCV_FISHEYE");
  EXPECT_CONTAINS(fisheye, "PINHOLE, OPENCV and FULL_OPENCV");
  EXPECT_CONTAINS(ReadSmallModelWith("cameras.txt", "1 FOO 640 480 1\n"), "model 'FOO'");
  EXPECT_CONTAINS(ReadSmallModelWith("cameras.txt", "1 PINHOLE 640 480 500 500 3x0 240\n"),
                  "line 1: PARAMS is not a number: '3x0'");
  EXPECT_CONTAINS(ReadSmallModelWith("cameras.txt", kCameras + kCameras.substr(10)),
                  "line 3: camera 1 appears twice (also line 2)");
}

TEST(ColmapModel, BadImages) {
  const auto with_line = [](int line, const std::string& text) {
    std::istringstream in(kImages);
    std::string out;
    int number = 0;
    for (std::string l; std::getline(in, l);) out += (++number == line ? text : l) + "\n";
    return ReadSmallModelWith("images.txt", out);
  };
  EXPECT_CONTAINS(with_line(2, "1 1 0 0 0 nan 0 0 1 a.png"), "line 2: TX is not a finite number");
  EXPECT_CONTAINS(with_line(2, "1 1 0 0 0 1e999 0 0 1 a.png"), "line 2: TX is not a finite");
  EXPECT_CONTAINS(with_line(2, "1 0 0 0 0 0 0 0 1 a.png"), "line 2: the quaternion");
  EXPECT_CONTAINS(with_line(2, "1 1 0 0 0 0 0 0 9 a.png"), "line 2: image 1 (a.png) uses camera 9");
  EXPECT_CONTAINS(with_line(2, "1 1 0 0 0 0 0 0 1 a b.png"), "line 2: expected IMAGE_ID");
  EXPECT_CONTAINS(with_line(3, "10 20 1 30"), "line 3: expected X Y POINT3D_ID");
  EXPECT_CONTAINS(with_line(5, "11 21 1 31 41 7"),
                  "line 4: 2D point 1 of image 2 refers to point 7, which is not in points3D.txt");
  EXPECT_CONTAINS(with_line(5, "11 21 1 31 41 1"), "whose track in");
  EXPECT_CONTAINS(with_line(4, "1 1 0 0 0 1 0 0 1 b.png"), "line 4: image 1 appears twice");
  EXPECT_CONTAINS(ReadSmallModelWith("images.txt", "1 1 0 0 0 0 0 0 1 a.png\n"),
                  "line 1: the file ends before the line of 2D points of image 1");
}

TEST(ColmapModel, BadPoints) {
  EXPECT_CONTAINS(ReadSmallModelWith("points3D.txt", "1 0 0 5 255 0\n"), "line 1: expected");
  EXPECT_CONTAINS(ReadSmallModelWith("points3D.txt", "1 0 0 5 255 256 0 0.5 1 0 2 0\n"),
                  "line 1: G must be an integer from 0 to 255");
  EXPECT_CONTAINS(ReadSmallModelWith("points3D.txt", "#\n1 0 0 5 255 0 0 0.5 1 0 9 0\n"),
                  "line 2: point 1's track refers to image 9, which is not in images.txt");
  EXPECT_CONTAINS(ReadSmallModelWith("points3D.txt", "1 0 0 5 255 0 0 0.5 1 0 2 5\n"),
                  "line 1: point 1's track refers to 2D point 5 of image 2, which has 2D "
                  "points 0 to 1 only");
  EXPECT_CONTAINS(ReadSmallModelWith("points3D.txt", "1 0 0 5 255 0 0 0.5 1 0 2 1\n"),
                  "gives that 2D point no 3D point");
  EXPECT_CONTAINS(ReadSmallModelWith("points3D.txt", "1 0 0 5 255 0 0 0.5 1 0 2 0 1 0\n"),
                  "lists 2D point 0 of image 1 twice");
}

TEST(ColmapModel, MissingFolderOrFiles) {
  ScratchDir dir;
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir / "nope"); }),
                  dir / "nope: no such folder");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir.Path()); }), "no COLMAP sparse model");
  WriteTextFile(dir / "cameras.txt", kCameras);
  WriteTextFile(dir / "points3D.txt", kPoints);
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir.Path()); }),
                  "text model is incomplete: images.txt is missing");
}

// cameras.bin holding camera 1, 640 x 480, of COLMAP model `model_id` (little-endian host).
std::string OneCameraBinary(std::uint32_t model_id, int num_params) {
  const auto bytes = [](auto value) {
    return std::string(reinterpret_cast<const char*>(&value), sizeof value);
  };
  return bytes(std::uint64_t{1}) + bytes(std::uint32_t{1}) + bytes(model_id) +
         bytes(std::uint64_t{640}) + bytes(std::uint64_t{480}) + std::string(8 * num_params, '\0');
}

TEST(ColmapModel, BadBinaryFiles) {
  ScratchDir dir;
  WriteColmapBinaryModel(dir.Path(), MakeModel());
  const std::string images = dir / "images.bin";
  std::filesystem::resize_file(images, std::filesystem::file_size(images) - 5);
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir.Path()); }),
                  dir / "images.bin: the file ends inside");
  WriteTextFile(dir / "cameras.bin", OneCameraBinary(5, 8));  // OPENCV_FISHEYE
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir.Path()); }),
                  dir / "cameras.bin: camera 1 has model OPENCV_FISHEYE");
  WriteTextFile(dir / "cameras.bin", OneCameraBinary(1, 4) + "x");  // PINHOLE
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir.Path()); }),
                  dir / "cameras.bin: 1 bytes follow the last record");
}

// A written model whose rig.txt is replaced by `rig` (lines after the magic line).
std::string ReadModelWithRigFile(const std::string& rig) {
  ScratchDir dir;
  WriteColmapTextModel(dir.Path(), MakeModel());
  WriteTextFile(dir / "rig.txt", rig);
  const std::string message = BadInputMessage([&] { ReadColmapModel(dir.Path()); });
  EXPECT_CONTAINS(message, dir / "rig.txt");
  return message;
}

TEST(RigFile, BadInput) {
  EXPECT_CONTAINS(ReadModelWithRigFile("colmap-rig 1\n"), "not a benthic rig file");
  EXPECT_CONTAINS(ReadModelWithRigFile("benthic-rig 2\n"), "newer benthic (rig file version 2");
  EXPECT_CONTAINS(ReadModelWithRigFile("benthic-rig 1\n#\nRIG 2 3\n"), "line 3: expected RIGHT");
  EXPECT_CONTAINS(ReadModelWithRigFile("benthic-rig 1\nFRAME 1 9 1 2 1 0 0 0 0 0 0\n"),
                  "line 2: frame 1 refers to rig 9");
  EXPECT_CONTAINS(ReadModelWithRigFile("benthic-rig 1\nRIG 2 3 5 1 0 0 0 0 0 0\n"
                                       "FRAME 1 2 1 99 1 0 0 0 0 0 0\n"),
                  "line 3: the right image 99 is not in the model");
  EXPECT_CONTAINS(ReadModelWithRigFile("benthic-rig 1\nRIG 2 3 5 1 0 0 0 0 0 0\n"
                                       "FRAME 1 2 1 2 1 0 0 0 0 0 0\n"),
                  "line 3: frame 1: the left image's cam_from_world differs");
}

TEST(RigFile, PosesMustFollowTheRig) {
  ScratchDir dir;
  Reconstruction model = MakeModel();
  model.images.at(ImageId(4)).cam_from_world.translation.x() += 1e-9;  // within tolerance
  WriteColmapTextModel(dir.Path(), model);
  EXPECT_EQ(ReadColmapModel(dir.Path()).frames.size(), 3u);
  model.images.at(ImageId(4)).cam_from_world.translation.x() += 1e-3;
  WriteColmapTextModel(dir.Path(), model);
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapModel(dir.Path()); }),
                  "frame 11: the right image's cam_from_world differs");
}

}  // namespace
}  // namespace benthic
