#include "survey.h"

#include <algorithm>
#include <cstdio>

namespace benthic::testing {

void WriteSurveyImages(const std::string& dir, const SurveySpec& spec) {
  for (int i = 0; i < spec.frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "img_%04d", i);
    WriteTestImage(dir + "/cam0/" + name + spec.extension, spec.width, spec.height, 2 * i);
    WriteTestImage(dir + "/cam1/" + name + spec.extension, spec.width, spec.height, 2 * i + 1);
  }
}

std::string CalibrationYaml(const CalibrationSpec& c) {
  const auto matrix = [](const std::string& name, int rows, int cols, const std::string& data) {
    if (rows == 1) cols = static_cast<int>(std::count(data.begin(), data.end(), ',')) + 1;
    return name + ": !!opencv-matrix\n   rows: " + std::to_string(rows) +
           "\n   cols: " + std::to_string(cols) + "\n   dt: d\n   data: [ " + data + " ]\n";
  };
  const std::string k = c.fx + ", 0, 31.5, 0, " + c.fx + ", 23.5, 0, 0, 1";
  return "%YAML:1.0\n---\nimage_width: " + std::to_string(c.width) +
         "\nimage_height: " + std::to_string(c.height) + "\n" + matrix("K1", 3, 3, k) +
         matrix("D1", 1, 5, c.d1) + matrix("K2", 3, 3, k) + matrix("D2", 1, 5, c.d1) +
         matrix("R", 3, 3, c.r) + matrix("T", 3, 1, c.t);
}

std::string InitCommand(const std::string& project, const std::string& survey,
                        const std::string& calibration, const std::string& extra) {
  return Quote(Tool("benthic-init")) + " --project " + Quote(project) + " --left " +
         Quote(survey + "/cam0") + " --right " + Quote(survey + "/cam1") + " --calibration " +
         Quote(calibration) + " --progress none " + extra;
}

}  // namespace benthic::testing
