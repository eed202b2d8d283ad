#include "benthic/init/default_camera.h"

#include <algorithm>
#include <cmath>

namespace benthic {
namespace {

const double kFullFrameDiagonalMm = std::hypot(36.0, 24.0);  // the 35 mm frame, 43.27 mm
constexpr double kDefaultFocalFactor = 1.2;         // COLMAP's guess: 1.2 x the larger side

}  // namespace

double ExifFocalLengthPx(const ImageInfo& info) {
  double f = 0;
  if (info.focal_length_mm > 0 && info.focal_plane_px_per_mm > 0) {
    const double scale = info.exif_width > 0 ? static_cast<double>(info.width) / info.exif_width : 1;
    f = info.focal_length_mm * info.focal_plane_px_per_mm * scale;
  } else if (info.focal_length_35mm > 0) {
    f = info.focal_length_35mm / kFullFrameDiagonalMm * std::hypot(info.width, info.height);
  }
  const double side = std::max(info.width, info.height);
  return std::isfinite(f) && f >= 0.1 * side && f <= 10 * side ? f : 0;
}

GuessedCamera GuessCamera(const ImageInfo& info) {
  GuessedCamera guess;
  double f = ExifFocalLengthPx(info);
  guess.source = f > 0 ? IntrinsicsSource::kExif : IntrinsicsSource::kDefault;
  if (f == 0) f = kDefaultFocalFactor * std::max(info.width, info.height);
  Eigen::Matrix3d K;
  K << f, 0, info.width / 2.0 - kColmapPixelOffset, 0, f, info.height / 2.0 - kColmapPixelOffset,
      0, 0, 1;
  guess.camera = CameraFromOpenCv(K, {}, info.width, info.height);
  return guess;
}

}  // namespace benthic
