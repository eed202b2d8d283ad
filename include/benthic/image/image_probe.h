#pragma once
// Reading image headers (and, on request, whole images) through OpenImageIO, to check the
// inputs of a project before anything is written.
#include <map>
#include <string>

#include "benthic/core/ids.h"

namespace benthic {

class Database;

struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::string format;     // OpenImageIO's format name: "jpeg", "png", "tiff", ...
  int bits_per_sample = 0;
  // The EXIF focal length tags, 0 when the header has none (benthic-init's default camera).
  double focal_length_mm = 0;        // Exif:FocalLength, the lens's focal length in mm
  double focal_length_35mm = 0;      // Exif:FocalLengthIn35mmFilm, the 35 mm equivalent in mm
  double focal_plane_px_per_mm = 0;  // Exif:FocalPlaneXResolution in pixels per mm (its unit,
                                     // Exif:FocalPlaneResolutionUnit, converted: inch, cm, mm)
  int exif_width = 0;                // Exif:PixelXDimension: the width the focal plane's
                                     // resolution refers to (0: the image's)
};

enum class VerifyLevel {
  kHeader,  // read the header: type, size, channels
  kFull,    // also decode every pixel, which catches truncated and corrupt files
};

// Throws BadInput naming `path` when it is missing, not an image OpenImageIO can read, declares
// more pixels than can be decoded (CheckDecodable), or (kFull) its pixels cannot all be decoded.
ImageInfo ProbeImage(const std::string& path, VerifyLevel level = VerifyLevel::kHeader);

// Throws BadInput naming `path` when an image of `width` x `height` x `channels`, decoded at
// `bytes_per_sample`, would need more memory than the machine has, or more than 2^31 pixels (a
// header claiming 100000 x 100000 ran out of memory with a bare std::bad_alloc): checked from
// the header, before anything is allocated.
void CheckDecodable(const std::string& path, long long width, long long height, int channels,
                    int bytes_per_sample);

// The size an image must have (its camera's), and how a message names that camera and what was
// made from the image's size.
struct ExpectedSize {
  int width = 0;
  int height = 0;
  std::string camera = "its camera in the project";  // "its camera (left/0001.png in the model)"
  std::string since = "benthic-init";                 // "the model was made"
};

// Throws BadInput naming `path` when `width` x `height` is not `expected`'s: "the image was
// replaced after <since>".
void CheckImageSize(const std::string& path, int width, int height, const ExpectedSize& expected);

// The camera size of every image of the project, by id (from its cameras table).
std::map<ImageId, ExpectedSize> CameraSizes(const Database& db);

// Reads the header of each of `paths` (image id -> file: the originals or the copies a stage
// reads) and throws BadInput naming the first that is not its camera's size: an image replaced
// after benthic-init by one of another size, which would put keypoints outside the camera. An
// unreadable header is left for the stage to report when it decodes the image.
void CheckImagesFitTheirCameras(const Database& db, const std::map<ImageId, std::string>& paths);

// True for the file name extensions benthic treats as images (case-insensitive):
// .jpg .jpeg .png .tif .tiff .bmp .pgm .ppm .pnm .exr
bool HasImageExtension(const std::string& path);

}  // namespace benthic
