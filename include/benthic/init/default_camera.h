#pragma once
// The camera benthic-init gives images that come without a calibration (docs/init.md, "Without
// a calibration"): a pinhole camera with the principal point at the image centre and no
// distortion, whose focal length comes from the image's EXIF tags when they give one, else
// COLMAP's guess, 1.2 x the larger image side. Either is a guess: benthic-sfm refines it
// (self-calibration, docs/sfm.md). The project records where each camera's intrinsics came from
// in benthic_meta (core/intrinsics_source.h).
#include <string>

#include "benthic/camera/camera.h"
#include "benthic/core/intrinsics_source.h"
#include "benthic/image/image_probe.h"

namespace benthic {

// The EXIF focal length in pixels, 0 when the tags give none or an implausible one (outside
// 0.1 to 10 times the larger image side). From the lens's focal length times the focal plane's
// resolution (scaled from Exif:PixelXDimension to the image's width) when both are there, else
// from the 35 mm equivalent: f35 / 43.27 mm (the 35 mm frame's diagonal) x the image diagonal.
double ExifFocalLengthPx(const ImageInfo& info);

struct GuessedCamera {
  Camera camera;  // OPENCV, fx = fy, principal point at the centre, no distortion
  IntrinsicsSource source = IntrinsicsSource::kDefault;
};

// The default camera of an image of `info`'s size.
GuessedCamera GuessCamera(const ImageInfo& info);

}  // namespace benthic
