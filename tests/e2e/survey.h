#pragma once
// A small stereo survey on disk for the end-to-end tests: cam0/ and cam1/ folders of textured
// images and a calibration file in OpenCV's YAML, with knobs to break each part.
#include <string>

#include "testing/testing.h"

namespace benthic::testing {

struct SurveySpec {
  int frames = 4;
  int width = 64;
  int height = 48;
  std::string extension = ".png";
};

// Writes <dir>/cam0/img_0000.png ... and <dir>/cam1/img_0000.png ...
void WriteSurveyImages(const std::string& dir, const SurveySpec& spec);

struct CalibrationSpec {
  int width = 64;
  int height = 48;
  std::string fx = "50.0";
  std::string d1 = "0.01, -0.002, 0.0, 0.0, 0.0";
  std::string r = "1, 0, 0, 0, 1, 0, 0, 0, 1";
  std::string t = "-0.12, 0.0, 0.0";
};

// An OpenCV FileStorage YAML calibration (K1 D1 K2 D2 R T image_width image_height).
std::string CalibrationYaml(const CalibrationSpec& spec);

// The benthic-init command line for a survey written by WriteSurveyImages.
std::string InitCommand(const std::string& project, const std::string& survey,
                        const std::string& calibration, const std::string& extra = "");

}  // namespace benthic::testing
