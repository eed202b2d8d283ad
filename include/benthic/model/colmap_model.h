#pragma once
// COLMAP's sparse model folder, read and written as COLMAP 3.8 does.
//
// Text (what benthic writes): '#' lines are comments; numbers are written with 17 significant
// digits (COLMAP's precision), so that a write/read round trip gives back every double exactly.
//   cameras.txt   CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]
//   images.txt    two lines per registered image:
//                   IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME      (cam_from_world)
//                   X Y POINT3D_ID for every 2D point, POINT3D_ID -1 when it has no 3D point
//                 (an empty second line for an image without 2D points; NAME has no spaces)
//   points3D.txt  POINT3D_ID X Y Z R G B ERROR TRACK[] as (IMAGE_ID POINT2D_IDX)
// Binary (what `colmap mapper` writes), little-endian, each file a uint64 count then records:
//   cameras.bin   uint32 camera_id, int32 model_id, uint64 width, uint64 height,
//                 float64 params[n] (n fixed by the model, not stored)
//   images.bin    uint32 image_id, float64 qw qx qy qz tx ty tz, uint32 camera_id,
//                 NAME NUL-terminated, uint64 num_points2d, then per 2D point float64 x, y and
//                 uint64 point3d_id (2^64 - 1: no 3D point)
//   points3D.bin  uint64 point3d_id, float64 x y z, uint8 r g b, float64 error,
//                 uint64 track_length, then per element uint32 image_id, uint32 point2d_idx
// A stereo model also has benthic's rig.txt (rig_file.h) beside them; COLMAP ignores it.
//
// Camera models: PINHOLE, OPENCV and FULL_OPENCV are benthic's own (camera.h). SIMPLE_PINHOLE
// (f cx cy), SIMPLE_RADIAL (f cx cy k) and RADIAL (f cx cy k1 k2) are read as OPENCV with
// fx = fy = f, k1 (, k2) and zero p1 p2: the same projection, since COLMAP's radial term
// u * (k1 r^2 + k2 r^4) is OpenCV's. Any other model is refused with BadInput.
//
// Every reader error is a BadInput naming the file (and the line in a text file).
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "benthic/model/reconstruction.h"

namespace benthic {

// Writes cameras.txt, images.txt and points3D.txt (and rig.txt when model.rigs is not empty;
// a stale rig.txt is removed otherwise) into `dir`, created when needed. Each file is written
// atomically. BadInput when `dir` cannot be written or an image name holds white space.
void WriteColmapTextModel(const std::string& dir, const Reconstruction& model);
// The same model as cameras.bin, images.bin and points3D.bin (and rig.txt).
void WriteColmapBinaryModel(const std::string& dir, const Reconstruction& model);

// Reads the model in `dir`: the text files when all three are there, else the binary ones
// (COLMAP itself prefers the binary files; a warning is logged when both are present), then
// rig.txt when present.
Reconstruction ReadColmapModel(const std::string& dir);
// The three text or binary files only (no rig.txt).
Reconstruction ReadColmapTextModel(const std::string& dir);
Reconstruction ReadColmapBinaryModel(const std::string& dir);

// --- One text file on its own ---
// For a reader that needs one file of a model (benthic-eval reads points3D.txt without the
// rest, and the poses of images.txt), and what ReadColmapTextModel reads each file with.
// Records come in file order with the line each starts on. A file is checked on its own (its
// fields, numbers, an id given twice), not its links to the other files (CheckColmapModelLinks).

struct ColmapTextImage {
  ModelImage image;
  std::size_t line = 0;
};
struct ColmapTextPoint {
  Point3DId id;
  Point3D point;
  std::size_t line = 0;
};

// kSkip passes over each image's line of 2D points unread (points2d, point3d_ids stay empty).
enum class ColmapPoints2D { kRead, kSkip };

std::vector<ColmapTextImage> ReadColmapImagesText(const std::string& path,
                                                  ColmapPoints2D points2d = ColmapPoints2D::kRead);
std::vector<ColmapTextPoint> ReadColmapPointsText(const std::string& path);

// --- Shared by the text and the binary readers ---

// COLMAP 3.8's camera models: id <-> name, and the number of parameters (0 for an unknown id).
int ColmapCameraModelId(const std::string& name);  // -1 for an unknown name
std::string ColmapCameraModelName(int model_id);   // "" for an unknown id
int ColmapCameraModelParamCount(int model_id);

// A COLMAP camera as a benthic camera (converting the SIMPLE_* and RADIAL models, see above).
// BadInput starting with `where` for another model or a wrong number of parameters.
Camera CameraFromColmap(CameraId camera_id, int model_id, int width, int height,
                        const std::vector<double>& params, const std::string& where);

// An image pose as COLMAP stores it (QW QX QY QZ TX TY TZ). The quaternion is normalised as
// COLMAP does, except when it is unit to the last digits: kept as it is, a pose that benthic
// wrote reads back bit for bit. BadInput starting with `where` for a zero quaternion.
Rigid3d PoseFromColmap(const std::array<double, 7>& qt, const std::string& where);

// Where each record of a model was read, for messages.
struct ColmapModelSource {
  std::string cameras_path, images_path, points_path;
  std::map<ImageId, std::size_t> image_lines;    // text files: the line of each image
  std::map<Point3DId, std::size_t> point_lines;  // text files: the line of each point
  std::string Image(ImageId id) const;           // "<images_path> line 7" or "<images_path>"
  std::string Point(Point3DId id) const;
};

// Checks the links between the parts of a model: every image's camera exists, every track
// element names an existing image and 2D point, and the 2D points' point3d_ids and the
// tracks say the same thing. BadInput naming the file (and line) otherwise.
void CheckColmapModelLinks(const Reconstruction& model, const ColmapModelSource& source);

}  // namespace benthic
