// One file of a COLMAP text model read on its own (what benthic-eval reads): records in file
// order with their lines, no check of the links to the other files, the 2D points passed over
// on request, and bad input naming the file and line.
#include <gtest/gtest.h>

#include "benthic/model/colmap_model.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

TEST(ColmapText, PointsFileReadsAloneInFileOrder) {
  ScratchDir dir;
  // Point 7's track names image 9, which no images.txt holds: one file is read on its own.
  WriteTextFile(dir / "points3D.txt", "# 3D point list\n7 1.5 -2 3.25 10 20 30 0.5 9 4\n\n"
                                      "1 0.125 0 -1e-3 255 0 128 2 \n");
  const std::vector<ColmapTextPoint> points = ReadColmapPointsText(dir / "points3D.txt");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].id, Point3DId(7));
  EXPECT_EQ(points[0].line, 2u);
  EXPECT_EQ(points[0].point.xyz, Eigen::Vector3d(1.5, -2, 3.25));
  EXPECT_EQ(points[0].point.rgb, (std::array<std::uint8_t, 3>{10, 20, 30}));
  EXPECT_EQ(points[0].point.error, 0.5);
  EXPECT_EQ(points[0].point.track, (std::vector<TrackElement>{{ImageId(9), 4}}));
  EXPECT_EQ(points[1].id, Point3DId(1));
  EXPECT_EQ(points[1].line, 4u);
  EXPECT_EQ(points[1].point.xyz, Eigen::Vector3d(0.125, 0, -1e-3));
  EXPECT_TRUE(points[1].point.track.empty());
}

TEST(ColmapText, ImagesFileReadsAloneWithOrWithoutItsPoints2D) {
  ScratchDir dir;
  // Image 5's camera 3 is in no cameras.txt; image 2's 2D points are malformed (5 numbers).
  WriteTextFile(dir / "images.txt", "# Image list\n5 0 1 0 0 0.5 -1 2 3 left/0001.png\n"
                                    "10 20 -1 30.5 40 4\n2 1 0 0 0 0 0 1 1 left/0000.png\n"
                                    "10 20 1 -1 3\n");
  const std::vector<ColmapTextImage> poses =
      ReadColmapImagesText(dir / "images.txt", ColmapPoints2D::kSkip);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].image.image_id, ImageId(5));
  EXPECT_EQ(poses[0].line, 2u);
  EXPECT_EQ(poses[0].image.camera_id, CameraId(3));
  EXPECT_EQ(poses[0].image.name, "left/0001.png");
  EXPECT_EQ(poses[0].image.cam_from_world.rotation.coeffs(), Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_EQ(poses[0].image.cam_from_world.translation, Eigen::Vector3d(0.5, -1, 2));
  EXPECT_TRUE(poses[0].image.points2d.empty());
  EXPECT_EQ(poses[1].image.image_id, ImageId(2));
  EXPECT_EQ(poses[1].line, 4u);
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapImagesText(dir / "images.txt"); }),
                  dir / "images.txt line 5: expected X Y POINT3D_ID for every 2D point of image 2");
  WriteTextFile(dir / "images.txt", "5 0 1 0 0 0.5 -1 2 3 left/0001.png\n10 20 -1 30.5 40 4\n");
  const std::vector<ColmapTextImage> full = ReadColmapImagesText(dir / "images.txt");
  ASSERT_EQ(full.size(), 1u);
  EXPECT_EQ(full[0].image.points2d,
            (std::vector<Eigen::Vector2d>{Eigen::Vector2d(10, 20), Eigen::Vector2d(30.5, 40)}));
  EXPECT_EQ(full[0].image.point3d_ids, (std::vector<Point3DId>{Point3DId(-1), Point3DId(4)}));
}

TEST(ColmapText, BadFilesNameTheFileAndLine) {
  ScratchDir dir;
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapPointsText(dir / "points3D.txt"); }),
                  dir / "points3D.txt: cannot be read");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapImagesText(dir / "images.txt"); }),
                  dir / "images.txt: cannot be read");
  WriteTextFile(dir / "points3D.txt", "1 0 0 0 1 2 3 0.5\n#\n1 0 0 0 1 2 3 0.5\n");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapPointsText(dir / "points3D.txt"); }),
                  dir / "points3D.txt line 3: point 1 appears twice (also line 1)");
  WriteTextFile(dir / "points3D.txt", "1 0 0 0 1 2 3\n");
  EXPECT_CONTAINS(BadInputMessage([&] { ReadColmapPointsText(dir / "points3D.txt"); }),
                  dir / "points3D.txt line 1: expected POINT3D_ID X Y Z R G B ERROR TRACK[]");
  WriteTextFile(dir / "images.txt", "1 1 0 0 0 0 0 1 1 a.png\n\n1 1 0 0 0 0 0 1 1 b.png\n\n");
  EXPECT_CONTAINS(
      BadInputMessage([&] { ReadColmapImagesText(dir / "images.txt", ColmapPoints2D::kSkip); }),
      dir / "images.txt line 3: image 1 appears twice (also line 1)");
  WriteTextFile(dir / "images.txt", "1 1 0 0 0 0 0 1 1 a.png\n");
  EXPECT_CONTAINS(
      BadInputMessage([&] { ReadColmapImagesText(dir / "images.txt", ColmapPoints2D::kSkip); }),
      "line 1: the file ends before the line of 2D points of image 1");
}

}  // namespace
}  // namespace benthic
