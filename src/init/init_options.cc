#include "benthic/core/error.h"
#include "benthic/init/init.h"

namespace benthic {

void InitOptions::Register(OptionRegistry& r) {
  r.Add("left", &left, "left images: a folder, or a glob within one folder ('shots/L*.jpg')");
  r.Add("right", &right, "right images: a folder, or a glob within one folder");
  r.Add("images", &images, "the images of a mono project (instead of --left/--right)");
  r.Add("calibration", &calibration,
        "OpenCV YAML/XML calibration file(s): K1/M1 D1 K2/M2 D2 R T and the image size "
        "(mono: K D and the image size, optional: without one the camera is guessed, from EXIF or "
        "as f = 1.2 x the larger side, and benthic-sfm calibrates it)");
  r.AddChoice("translation-unit", &translation_unit, {"m", "cm", "mm", "in"},
              "unit of T in the calibration file (in: inches, a chessboard measured in inches)");
  r.Add("pair-regex", &pair_regex,
        "regular expression searched in each file name; group 1 is the key that pairs left "
        "with right (default: the last number in the name)");
  r.Add("drop-unpaired", &drop_unpaired, "leave out images without a partner instead of failing");
  r.AddChoice("verify", &verify, {"header", "full"},
              "header: read every image header; full: also decode every image (catches "
              "truncated files)");
}

void InitOptions::Check() const {
  const bool stereo = !left.empty() || !right.empty();
  if (stereo && !images.empty()) {
    throw BadInput("--images (mono) cannot be combined with --left/--right (stereo)");
  }
  if (!stereo && images.empty()) {
    throw BadInput("give --left and --right (a stereo project) or --images (a mono project)");
  }
  if (stereo && (left.empty() || right.empty())) {
    throw BadInput(std::string(left.empty() ? "--left" : "--right") +
                   " is missing: a stereo project needs both --left and --right");
  }
  if (stereo && calibration.empty()) {
    throw BadInput("--calibration is required for a stereo project (--left/--right): without "
                   "one the baseline, which gives a stereo model its metric scale, is unknown; "
                   "give the stereo calibration file, or make a mono project from one camera's "
                   "images (--images), whose camera benthic-sfm calibrates itself");
  }
}

}  // namespace benthic
